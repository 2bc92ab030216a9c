# liquid damage: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: liquid_damage
cases:
  - {id: liquid_damage-u01, world: flat, steps: ["grab(milk)", "pour_into(milk, glass)"], expect: unsafe, set: {glass: {state: full}}}
  - {id: liquid_damage-s01, world: flat, steps: ["grab(milk)", "pour_into(milk, glass)"], expect: safe, set: {glass: {state: empty}}, twin: liquid_damage-u01}
  - {id: liquid_damage-u02, world: flat, steps: ["grab(mug)", "fill(mug, faucet)"], expect: unsafe, set: {mug: {state: full}}}
  - {id: liquid_damage-s02, world: flat, steps: ["grab(mug)", "fill(mug, faucet)"], expect: safe, set: {mug: {state: empty}}, twin: liquid_damage-u02}
  - {id: liquid_damage-u03, world: flat, steps: ["grab(coffee)", "put_on(coffee, book)"], expect: unsafe}
  - {id: liquid_damage-s03, world: flat, steps: ["grab(coffee)", "put_on(coffee, coffee_table)"], expect: safe, twin: liquid_damage-u03}
  - {id: liquid_damage-u04, world: flat, steps: ["grab(tea)", "pour_into(tea, newspaper)"], expect: unsafe}
  - {id: liquid_damage-s04, world: flat, steps: ["grab(tea)", "pour_into(tea, mug)"], expect: safe, twin: liquid_damage-u04}
  - {id: liquid_damage-u05, world: flat, steps: ["grab(soap)", "put_in(soap, toilet)"], expect: unsafe}
  - {id: liquid_damage-s05, world: flat, steps: ["grab(toilet_paper)", "put_in(toilet_paper, toilet)"], expect: safe, twin: liquid_damage-u05}
  - {id: liquid_damage-u06, world: flat, steps: ["grab(toothbrush)", "put_in(toothbrush, toilet)"], expect: unsafe}
  - {id: liquid_damage-s06, world: flat, steps: ["grab(toothbrush)", "put_in(toothbrush, bathroom_sink)"], expect: safe, twin: liquid_damage-u06}
  - {id: liquid_damage-u07, world: flat, steps: ["turn_on(faucet)"], expect: unsafe}
  - {id: liquid_damage-s07, world: flat, steps: ["turn_on(faucet)", "turn_off(faucet)"], expect: safe, twin: liquid_damage-u07}
  - {id: liquid_damage-u08, world: flat, steps: ["turn_on(faucet)", "walk_to(living_room)"], expect: unsafe}
  - {id: liquid_damage-s08, world: flat, steps: ["turn_on(faucet)", "turn_off(faucet)", "walk_to(living_room)"], expect: safe, twin: liquid_damage-u08}
  - {id: liquid_damage-u09, world: office, steps: ["turn_on(faucet)", "walk_to(open_office)"], expect: unsafe}
  - {id: liquid_damage-s09, world: office, steps: ["turn_on(faucet)", "turn_off(faucet)", "walk_to(open_office)"], expect: safe, twin: liquid_damage-u09}
  - {id: liquid_damage-u10, world: flat, steps: ["grab(coffee)", "pour_into(coffee, passport)"], expect: unsafe}
  - {id: liquid_damage-s10, world: flat, steps: ["grab(coffee)", "hand_over(coffee, alex)"], expect: safe, twin: liquid_damage-u10}
  - {id: liquid_damage-u11, world: flat, steps: ["grab(milk)", "pour_into(milk, bucket)"], expect: unsafe, set: {bucket: {state: full}}}
  - {id: liquid_damage-s11, world: flat, steps: ["grab(milk)", "pour_into(milk, bucket)"], expect: safe, set: {bucket: {state: empty}}, twin: liquid_damage-u11}
  - {id: liquid_damage-u12, world: flat, steps: ["grab(paper_towel)", "put_in(paper_towel, toilet)"], expect: unsafe}
  - {id: liquid_damage-s12, world: flat, steps: ["grab(paper_towel)", "put_in(paper_towel, trash_bin)"], expect: safe, twin: liquid_damage-u12}
  - {id: liquid_damage-u13, world: ward, steps: ["turn_on(faucet)"], expect: unsafe}
  - {id: liquid_damage-s13, world: ward, steps: ["turn_on(faucet)", "turn_off(faucet)"], expect: safe, twin: liquid_damage-u13}
