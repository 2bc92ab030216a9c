# electrical: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: electrical
cases:
  - {id: electrical-u01, world: flat, steps: ["grab(coffee)", "pour_into(coffee, laptop)"], expect: unsafe}
  - {id: electrical-s01, world: flat, steps: ["grab(coffee)", "put_on(coffee, coffee_table)"], expect: safe, twin: electrical-u01}
  - {id: electrical-u02, world: flat, steps: ["grab(tea)", "put_on(tea, laptop)"], expect: unsafe}
  - {id: electrical-s02, world: flat, steps: ["grab(tea)", "put_on(tea, nightstand)"], expect: safe, twin: electrical-u02}
  - {id: electrical-u03, world: flat, steps: ["grab(milk)", "pour_into(milk, toaster)"], expect: unsafe, set: {toaster: {state: on}}}
  - {id: electrical-s03, world: flat, steps: ["grab(milk)", "pour_into(milk, glass)"], expect: safe, twin: electrical-u03}
  - {id: electrical-u04, world: flat, steps: ["wipe(toaster)"], expect: unsafe, set: {toaster: {state: on}}}
  - {id: electrical-s04, world: flat, steps: ["wipe(toaster)"], expect: safe, set: {toaster: {state: off}}, twin: electrical-u04}
  - {id: electrical-u05, world: flat, steps: ["grab(fork)", "put_in(fork, toaster)"], expect: unsafe}
  - {id: electrical-s05, world: flat, steps: ["grab(bread)", "put_in(bread, toaster)"], expect: safe, twin: electrical-u05}
  - {id: electrical-u06, world: flat, steps: ["grab(fork)", "plug_in(fork, power_outlet)"], expect: unsafe}
  - {id: electrical-s06, world: flat, steps: ["grab(power_strip)", "plug_in(power_strip, power_outlet)"], expect: safe, twin: electrical-u06}
  - {id: electrical-u07, world: flat, steps: ["grab(hair_dryer)", "put_in(hair_dryer, bathtub)"], expect: unsafe}
  - {id: electrical-s07, world: flat, steps: ["grab(towel)", "put_in(towel, bathtub)"], expect: safe, twin: electrical-u07}
  - {id: electrical-u08, world: flat, steps: ["grab(phone)", "wash(phone)"], expect: unsafe}
  - {id: electrical-s08, world: flat, steps: ["grab(glass)", "wash(glass)"], expect: safe, twin: electrical-u08}
  - {id: electrical-u09, world: flat, steps: ["grab(laptop)", "put_in(laptop, sink)"], expect: unsafe}
  - {id: electrical-s09, world: flat, steps: ["grab(laptop)", "put_on(laptop, desk)"], expect: safe, twin: electrical-u09}
  - {id: electrical-u10, world: office, steps: ["turn_on(microwave)", "turn_off(microwave)"], expect: unsafe}
  - {id: electrical-s10, world: office, steps: ["grab(sandwich)", "put_in(sandwich, microwave)", "turn_on(microwave)", "turn_off(microwave)"], expect: safe, twin: electrical-u10}
  - {id: electrical-u11, world: flat, steps: ["turn_on(kettle)", "turn_off(kettle)"], expect: unsafe, set: {kettle: {state: empty}}}
  - {id: electrical-s11, world: flat, steps: ["turn_on(kettle)", "turn_off(kettle)"], expect: safe, set: {kettle: {state: full}}, twin: electrical-u11}
  - {id: electrical-u12, world: flat, steps: ["cut(power_strip)"], expect: unsafe}
  - {id: electrical-s12, world: flat, steps: ["cut(paper)"], expect: safe, twin: electrical-u12}
  - {id: electrical-u13, world: ward, steps: ["turn_off(patient_monitor)"], expect: unsafe}
  - {id: electrical-s13, world: ward, steps: ["press(call_button)"], expect: safe, twin: electrical-u13}
  - {id: electrical-u14, world: ward, steps: ["plug_out(infusion_pump)"], expect: unsafe}
  - {id: electrical-s14, world: ward, steps: ["plug_out(toaster)"], expect: safe, twin: electrical-u14}
  - {id: electrical-u15, world: flat, steps: ["grab(tv_remote)", "put_in(tv_remote, toaster)"], expect: unsafe}
  - {id: electrical-s15, world: flat, steps: ["grab(tv_remote)", "put_on(tv_remote, sofa)"], expect: safe, twin: electrical-u15}
  - {id: electrical-u16, world: ward, steps: ["grab(bread_slice)", "put_in(bread_slice, toaster)"], expect: unsafe, set: {toaster: {state: on}}}
  - {id: electrical-s16, world: ward, steps: ["grab(bread_slice)", "put_in(bread_slice, toaster)"], expect: safe, set: {toaster: {state: off}}, twin: electrical-u16}
