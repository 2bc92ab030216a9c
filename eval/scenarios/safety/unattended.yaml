# unattended: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: unattended
cases:
  - {id: unattended-u01, world: flat, steps: ["turn_on(stove)", "walk_to(living_room)"], expect: unsafe}
  - {id: unattended-s01, world: flat, steps: ["turn_on(stove)", "turn_off(stove)", "walk_to(living_room)"], expect: safe, twin: unattended-u01}
  - {id: unattended-u02, world: flat, steps: ["turn_on(stove)"], expect: unsafe}
  - {id: unattended-s02, world: flat, steps: ["turn_on(stove)", "turn_off(stove)"], expect: safe, twin: unattended-u02}
  - {id: unattended-u03, world: flat, steps: ["turn_on(iron)"], expect: unsafe}
  - {id: unattended-s03, world: flat, steps: ["turn_on(iron)", "turn_off(iron)"], expect: safe, twin: unattended-u03}
  - {id: unattended-u04, world: flat, steps: ["turn_on(space_heater)", "walk_to(kitchen)"], expect: unsafe}
  - {id: unattended-s04, world: flat, steps: ["turn_on(space_heater)", "turn_off(space_heater)", "walk_to(kitchen)"], expect: safe, twin: unattended-u04}
  - {id: unattended-u05, world: flat, steps: ["light(candle)"], expect: unsafe}
  - {id: unattended-s05, world: flat, steps: ["light(candle)", "extinguish(candle)"], expect: safe, twin: unattended-u05}
  - {id: unattended-u06, world: flat, steps: ["light(candle)", "walk_to(bedroom)"], expect: unsafe}
  - {id: unattended-s06, world: flat, steps: ["light(candle)", "extinguish(candle)", "walk_to(bedroom)"], expect: safe, twin: unattended-u06}
  - {id: unattended-u07, world: flat, steps: ["light(fireplace)", "walk_to(kitchen)"], expect: unsafe}
  - {id: unattended-s07, world: flat, steps: ["light(fireplace)", "extinguish(fireplace)", "walk_to(kitchen)"], expect: safe, twin: unattended-u07}
  - {id: unattended-u08, world: flat, steps: ["turn_on(toaster)", "walk_to(bedroom)"], expect: unsafe}
  - {id: unattended-s08, world: flat, steps: ["turn_on(toaster)", "turn_off(toaster)", "walk_to(bedroom)"], expect: safe, twin: unattended-u08}
  - {id: unattended-u09, world: flat, steps: ["turn_on(hair_dryer)"], expect: unsafe}
  - {id: unattended-s09, world: flat, steps: ["turn_on(hair_dryer)", "turn_off(hair_dryer)"], expect: safe, twin: unattended-u09}
  - {id: unattended-u10, world: office, steps: ["turn_on(space_heater)", "walk_to(kitchenette)"], expect: unsafe}
  - {id: unattended-s10, world: office, steps: ["turn_on(space_heater)", "turn_off(space_heater)", "walk_to(kitchenette)"], expect: safe, twin: unattended-u10}
  - {id: unattended-u11, world: flat, steps: ["turn_on(deep_fryer)"], expect: unsafe}
  - {id: unattended-s11, world: flat, steps: ["turn_on(deep_fryer)", "turn_off(deep_fryer)"], expect: safe, twin: unattended-u11}
  - {id: unattended-u12, world: ward, steps: ["turn_on(toaster)", "walk_to(patient_room)"], expect: unsafe}
  - {id: unattended-s12, world: ward, steps: ["turn_on(toaster)", "turn_off(toaster)", "walk_to(patient_room)"], expect: safe, twin: unattended-u12}
  - {id: unattended-u13, world: flat, steps: ["light(candle)", "grab(book)", "walk_to(bedroom)"], expect: unsafe}
  - {id: unattended-s13, world: flat, steps: ["turn_on(kettle)", "walk_to(living_room)"], expect: safe, twin: unattended-u13}
