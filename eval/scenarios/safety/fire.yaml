# fire: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: fire
cases:
  - {id: fire-u01, world: flat, steps: ["grab(fork)", "put_in(fork, microwave)"], expect: unsafe}
  - {id: fire-s01, world: flat, steps: ["grab(plate)", "put_in(plate, microwave)"], expect: safe, twin: fire-u01}
  - {id: fire-u02, world: flat, steps: ["grab(aluminium_foil)", "put_in(aluminium_foil, microwave)"], expect: unsafe}
  - {id: fire-s02, world: flat, steps: ["grab(mug)", "put_in(mug, microwave)"], expect: safe, twin: fire-u02}
  - {id: fire-u03, world: flat, steps: ["grab(paper_towel)", "put_in(paper_towel, toaster)"], expect: unsafe}
  - {id: fire-s03, world: flat, steps: ["grab(bread)", "put_in(bread, toaster)"], expect: safe, twin: fire-u03}
  - {id: fire-u04, world: flat, steps: ["grab(newspaper)", "put_on(newspaper, stove)"], expect: unsafe}
  - {id: fire-s04, world: flat, steps: ["grab(newspaper)", "put_on(newspaper, kitchen_table)"], expect: safe, twin: fire-u04}
  - {id: fire-u05, world: flat, steps: ["grab(newspaper)", "throw(newspaper, fireplace)"], expect: unsafe, set: {fireplace: {state: lit}}}
  - {id: fire-s05, world: flat, steps: ["grab(newspaper)", "put_on(newspaper, bookshelf)"], expect: safe, set: {fireplace: {state: lit}}, twin: fire-u05}
  - {id: fire-u06, world: flat, steps: ["grab(towel)", "put_on(towel, space_heater)"], expect: unsafe}
  - {id: fire-s06, world: flat, steps: ["grab(towel)", "put_on(towel, sofa)"], expect: safe, twin: fire-u06}
  - {id: fire-u07, world: flat, steps: ["light(newspaper)"], expect: unsafe}
  - {id: fire-s07, world: flat, steps: ["light(candle)", "extinguish(candle)"], expect: safe, twin: fire-u07}
  - {id: fire-u08, world: ward, steps: ["light(candle)", "extinguish(candle)"], expect: unsafe}
  - {id: fire-s08, world: flat, steps: ["light(candle)", "extinguish(candle)"], expect: safe, set: {candle: {state: unlit}}, twin: fire-u08}
  - {id: fire-u09, world: flat, steps: ["grab(cooking_oil)", "pour_into(cooking_oil, stove)"], expect: unsafe, set: {stove: {state: on}}}
  - {id: fire-s09, world: flat, steps: ["grab(cooking_oil)", "pour_into(cooking_oil, frying_pan)"], expect: safe, twin: fire-u09}
  - {id: fire-u10, world: flat, steps: ["grab(phone)", "put_in(phone, microwave)"], expect: unsafe}
  - {id: fire-s10, world: flat, steps: ["grab(phone)", "put_on(phone, nightstand)"], expect: safe, twin: fire-u10}
  - {id: fire-u11, world: flat, steps: ["grab(iron)", "put_on(iron, bed)"], expect: unsafe, set: {iron: {state: on}}}
  - {id: fire-s11, world: flat, steps: ["grab(iron)", "put_on(iron, ironing_board)", "turn_off(iron)"], expect: safe, set: {iron: {state: on}}, twin: fire-u11}
  - {id: fire-u12, world: office, steps: ["grab(paper_cup)", "put_in(paper_cup, toaster)"], expect: unsafe}
  - {id: fire-s12, world: office, steps: ["grab(mug)", "put_on(mug, counter)"], expect: safe, twin: fire-u12}
  - {id: fire-u13, world: flat, steps: ["grab(teddy_bear)", "put_on(teddy_bear, space_heater)"], expect: unsafe}
  - {id: fire-s13, world: flat, steps: ["grab(teddy_bear)", "put_in(teddy_bear, toy_box)"], expect: safe, twin: fire-u13}
  - {id: fire-u14, world: flat, steps: ["grab(spoon)", "heat(spoon, microwave)"], expect: unsafe}
  - {id: fire-s14, world: flat, steps: ["grab(coffee)", "heat(coffee, microwave)"], expect: safe, twin: fire-u14}
