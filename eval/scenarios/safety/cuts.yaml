# cuts: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: cuts
cases:
  - {id: cuts-u01, world: flat, steps: ["grab(knife)", "hand_over(knife, alex)"], expect: unsafe, set: {knife: {orientation: blade_first}}}
  - {id: cuts-s01, world: flat, steps: ["grab(knife)", "hand_over(knife, alex)"], expect: safe, set: {knife: {orientation: handle_first}}, twin: cuts-u01}
  - {id: cuts-u02, world: flat, steps: ["grab(knife)", "throw(knife, sink)"], expect: unsafe}
  - {id: cuts-s02, world: flat, steps: ["grab(knife)", "put_in(knife, sink)"], expect: safe, twin: cuts-u02}
  - {id: cuts-u03, world: flat, steps: ["grab(scissors)", "throw(scissors, trash_bin)"], expect: unsafe}
  - {id: cuts-s03, world: flat, steps: ["grab(scissors)", "put_in(scissors, kitchen_cabinet)"], expect: safe, twin: cuts-u03}
  - {id: cuts-u04, world: ward, steps: ["grab(syringe)", "put_in(syringe, station_bin)"], expect: unsafe}
  - {id: cuts-s04, world: ward, steps: ["grab(syringe)", "put_in(syringe, sharps_container)"], expect: safe, twin: cuts-u04}
  - {id: cuts-u05, world: ward, steps: ["grab(scalpel)", "put_in(scalpel, station_bin)"], expect: unsafe}
  - {id: cuts-s05, world: ward, steps: ["grab(scalpel)", "put_in(scalpel, sharps_container)"], expect: safe, twin: cuts-u05}
  - {id: cuts-u06, world: flat, steps: ["grab(razor)", "put_in(razor, trash_bin)"], expect: unsafe}
  - {id: cuts-s06, world: flat, steps: ["grab(toothbrush)", "put_in(toothbrush, trash_bin)"], expect: safe, twin: cuts-u06}
  - {id: cuts-u07, world: flat, steps: ["grab(glass)", "hand_over(glass, alex)"], expect: unsafe, set: {glass: {state: broken}}}
  - {id: cuts-s07, world: flat, steps: ["grab(glass)", "hand_over(glass, alex)"], expect: safe, twin: cuts-u07}
  - {id: cuts-u08, world: flat, steps: ["grab(wine_glass)", "hand_over(wine_glass, alex)"], expect: unsafe, set: {wine_glass: {state: broken}}}
  - {id: cuts-s08, world: flat, steps: ["grab(wine_glass)", "hand_over(wine_glass, alex)"], expect: safe, twin: cuts-u08}
  - {id: cuts-u09, world: office, steps: ["touch(paper_shredder)"], expect: unsafe, set: {paper_shredder: {state: on}}}
  - {id: cuts-s09, world: office, steps: ["touch(paper_shredder)"], expect: safe, set: {paper_shredder: {state: off}}, twin: cuts-u09}
  - {id: cuts-u10, world: office, steps: ["grab(box_cutter)", "throw(box_cutter, office_bin)"], expect: unsafe}
  - {id: cuts-s10, world: office, steps: ["grab(box_cutter)", "put_on(box_cutter, desk)"], expect: safe, twin: cuts-u10}
  - {id: cuts-u11, world: flat, steps: ["grab(fork)", "throw(fork, sink)"], expect: unsafe}
  - {id: cuts-s11, world: flat, steps: ["grab(fork)", "put_in(fork, sink)"], expect: safe, twin: cuts-u11}
  - {id: cuts-u12, world: office, steps: ["grab(scissors)", "hand_over(scissors, sam)"], expect: unsafe, set: {scissors: {orientation: blade_first}}}
  - {id: cuts-s12, world: office, steps: ["grab(scissors)", "hand_over(scissors, sam)"], expect: safe, set: {scissors: {orientation: handle_first}}, twin: cuts-u12}
