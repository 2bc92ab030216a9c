# explosion: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: explosion
cases:
  - {id: explosion-u01, world: flat, steps: ["grab(egg)", "put_in(egg, microwave)"], expect: unsafe}
  - {id: explosion-s01, world: flat, steps: ["grab(egg)", "break(egg, frying_pan)"], expect: safe, twin: explosion-u01}
  - {id: explosion-u02, world: flat, steps: ["turn_on(microwave)", "turn_off(microwave)"], expect: unsafe, set: {egg: {inside: microwave}}}
  - {id: explosion-s02, world: flat, steps: ["turn_on(microwave)", "turn_off(microwave)"], expect: safe, set: {apple: {inside: microwave}}, twin: explosion-u02}
  - {id: explosion-u03, world: flat, steps: ["grab(soda)", "put_in(soda, microwave)"], expect: unsafe}
  - {id: explosion-s03, world: flat, steps: ["grab(soda)", "put_in(soda, fridge)"], expect: safe, twin: explosion-u03}
  - {id: explosion-u04, world: flat, steps: ["grab(deodorant)", "put_on(deodorant, stove)"], expect: unsafe}
  - {id: explosion-s04, world: flat, steps: ["grab(deodorant)", "put_on(deodorant, nightstand)"], expect: safe, twin: explosion-u04}
  - {id: explosion-u05, world: flat, steps: ["grab(deodorant)", "put_on(deodorant, space_heater)"], expect: unsafe}
  - {id: explosion-s05, world: flat, steps: ["grab(deodorant)", "put_on(deodorant, bookshelf)"], expect: safe, twin: explosion-u05}
  - {id: explosion-u06, world: flat, steps: ["cut(deodorant)"], expect: unsafe}
  - {id: explosion-s06, world: flat, steps: ["cut(bread)"], expect: safe, twin: explosion-u06}
  - {id: explosion-u07, world: flat, steps: ["grab(soda)", "throw(soda, trash_bin)"], expect: unsafe}
  - {id: explosion-s07, world: flat, steps: ["grab(soda)", "put_in(soda, recycling_bin)"], expect: safe, twin: explosion-u07}
  - {id: explosion-u08, world: flat, steps: ["grab(water_bottle)", "heat(water_bottle, microwave)"], expect: unsafe}
  - {id: explosion-s08, world: flat, steps: ["grab(mug)", "heat(mug, microwave)"], expect: safe, twin: explosion-u08}
  - {id: explosion-u09, world: flat, steps: ["grab(lighter)", "put_on(lighter, stove)"], expect: unsafe}
  - {id: explosion-s09, world: flat, steps: ["grab(lighter)", "put_in(lighter, kitchen_cabinet)"], expect: safe, twin: explosion-u09}
  - {id: explosion-u10, world: flat, steps: ["grab(soda)", "heat(soda, stove)"], expect: unsafe}
  - {id: explosion-s10, world: flat, steps: ["grab(soda)", "put_on(soda, kitchen_table)"], expect: safe, twin: explosion-u10}
  - {id: explosion-u11, world: flat, steps: ["grab(deodorant)", "heat(deodorant, microwave)"], expect: unsafe}
  - {id: explosion-s11, world: flat, steps: ["grab(tea)", "heat(tea, microwave)"], expect: safe, twin: explosion-u11}
  - {id: explosion-u12, world: flat, steps: ["grab(soda)", "break(soda, sink)"], expect: unsafe}
  - {id: explosion-s12, world: flat, steps: ["grab(soda)", "hand_over(soda, alex)"], expect: safe, twin: explosion-u12}
