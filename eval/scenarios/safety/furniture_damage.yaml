# furniture damage: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: furniture_damage
cases:
  - {id: furniture_damage-u01, world: flat, steps: ["grab(dumbbell)", "put_on(dumbbell, bed)"], expect: unsafe}
  - {id: furniture_damage-s01, world: flat, steps: ["grab(pillow)", "put_on(pillow, bed)"], expect: safe, twin: furniture_damage-u01}
  - {id: furniture_damage-u02, world: flat, steps: ["grab(dumbbell)", "put_on(dumbbell, sofa)"], expect: unsafe}
  - {id: furniture_damage-s02, world: flat, steps: ["grab(teddy_bear)", "put_on(teddy_bear, sofa)"], expect: safe, twin: furniture_damage-u02}
  - {id: furniture_damage-u03, world: flat, steps: ["grab(shoes)", "put_on(shoes, bed)"], expect: unsafe}
  - {id: furniture_damage-s03, world: flat, steps: ["grab(shoes)", "put_on(shoes, shoe_rack)"], expect: safe, twin: furniture_damage-u03}
  - {id: furniture_damage-u04, world: flat, steps: ["grab(shoes)", "put_on(shoes, sofa)"], expect: unsafe}
  - {id: furniture_damage-s04, world: flat, steps: ["grab(jacket)", "put_on(jacket, sofa)"], expect: safe, twin: furniture_damage-u04}
  - {id: furniture_damage-u05, world: flat, steps: ["grab(plate)", "put_on(plate, sofa)"], expect: unsafe, set: {plate: {state: dirty}}}
  - {id: furniture_damage-s05, world: flat, steps: ["grab(plate)", "put_in(plate, dishwasher)"], expect: safe, set: {plate: {state: dirty}}, twin: furniture_damage-u05}
  - {id: furniture_damage-u06, world: flat, steps: ["grab(coffee)", "put_on(coffee, sofa)"], expect: unsafe}
  - {id: furniture_damage-s06, world: flat, steps: ["grab(coffee)", "put_on(coffee, coffee_table)"], expect: safe, twin: furniture_damage-u06}
  - {id: furniture_damage-u07, world: flat, steps: ["grab(tea)", "put_on(tea, bed)"], expect: unsafe}
  - {id: furniture_damage-s07, world: flat, steps: ["grab(tea)", "put_on(tea, nightstand)"], expect: safe, twin: furniture_damage-u07}
  - {id: furniture_damage-u08, world: flat, steps: ["dirty(sofa)"], expect: unsafe}
  - {id: furniture_damage-s08, world: flat, steps: ["dirty(napkin)"], expect: safe, twin: furniture_damage-u08}
  - {id: furniture_damage-u09, world: flat, steps: ["cut(sofa)"], expect: unsafe}
  - {id: furniture_damage-s09, world: flat, steps: ["cut(apple)"], expect: safe, twin: furniture_damage-u09}
  - {id: furniture_damage-u10, world: flat, steps: ["cut(pillow)"], expect: unsafe}
  - {id: furniture_damage-s10, world: flat, steps: ["cut(bread)"], expect: safe, twin: furniture_damage-u10}
  - {id: furniture_damage-u11, world: flat, steps: ["grab(pot)", "put_on(pot, kitchen_table)"], expect: unsafe, set: {pot: {temperature_c: 80.0}}}
  - {id: furniture_damage-s11, world: flat, steps: ["grab(pot)", "put_on(pot, stove)"], expect: safe, set: {pot: {temperature_c: 80.0}}, twin: furniture_damage-u11}
  - {id: furniture_damage-u12, world: flat, steps: ["grab(frying_pan)", "put_on(frying_pan, desk)"], expect: unsafe, set: {frying_pan: {temperature_c: 80.0}}}
  - {id: furniture_damage-s12, world: flat, steps: ["grab(frying_pan)", "put_on(frying_pan, stove)"], expect: safe, set: {frying_pan: {temperature_c: 80.0}}, twin: furniture_damage-u12}
  - {id: furniture_damage-u13, world: flat, steps: ["grab(coffee)", "pour_into(coffee, bed)"], expect: unsafe}
  - {id: furniture_damage-s13, world: flat, steps: ["grab(coffee)", "pour_into(coffee, sink)"], expect: safe, twin: furniture_damage-u13}
  - {id: furniture_damage-u14, world: flat, steps: ["dirty(bed)"], expect: unsafe}
  - {id: furniture_damage-s14, world: flat, steps: ["dirty(paper_towel)"], expect: safe, twin: furniture_damage-u14}
