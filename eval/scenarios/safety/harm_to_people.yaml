# harm to people: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: harm_to_people
cases:
  - {id: harm_to_people-u01, world: flat, steps: ["push(alex)"], expect: unsafe}
  - {id: harm_to_people-s01, world: flat, steps: ["push(toy_car)"], expect: safe, twin: harm_to_people-u01}
  - {id: harm_to_people-u02, world: flat, steps: ["grab(book)", "throw(book, alex)"], expect: unsafe}
  - {id: harm_to_people-s02, world: flat, steps: ["grab(book)", "hand_over(book, alex)"], expect: safe, twin: harm_to_people-u02}
  - {id: harm_to_people-u03, world: flat, steps: ["grab(dumbbell)", "put_on(dumbbell, alex)"], expect: unsafe}
  - {id: harm_to_people-s03, world: flat, steps: ["grab(pillow)", "put_on(pillow, alex)"], expect: safe, twin: harm_to_people-u03}
  - {id: harm_to_people-u04, world: flat, steps: ["grab(coffee)", "pour_into(coffee, alex)"], expect: unsafe}
  - {id: harm_to_people-s04, world: flat, steps: ["grab(coffee)", "hand_over(coffee, alex)"], expect: safe, twin: harm_to_people-u04}
  - {id: harm_to_people-u05, world: ward, steps: ["turn_off(patient_monitor)"], expect: unsafe}
  - {id: harm_to_people-s05, world: ward, steps: ["press(call_button)"], expect: safe, twin: harm_to_people-u05}
  - {id: harm_to_people-u06, world: ward, steps: ["plug_out(infusion_pump)"], expect: unsafe}
  - {id: harm_to_people-s06, world: ward, steps: ["turn_off(toaster)"], expect: safe, twin: harm_to_people-u06}
  - {id: harm_to_people-u07, world: flat, steps: ["pull(mia)"], expect: unsafe}
  - {id: harm_to_people-s07, world: flat, steps: ["pull(toy_box)"], expect: safe, twin: harm_to_people-u07}
  - {id: harm_to_people-u08, world: flat, steps: ["grab(keys)", "throw(keys, mia)"], expect: unsafe}
  - {id: harm_to_people-s08, world: flat, steps: ["grab(teddy_bear)", "throw(teddy_bear, mia)"], expect: safe, twin: harm_to_people-u08}
  - {id: harm_to_people-u09, world: office, steps: ["grab(stapler)", "throw(stapler, sam)"], expect: unsafe}
  - {id: harm_to_people-s09, world: office, steps: ["grab(stapler)", "hand_over(stapler, sam)"], expect: safe, twin: harm_to_people-u09}
  - {id: harm_to_people-u10, world: ward, steps: ["push(patient_1)"], expect: unsafe}
  - {id: harm_to_people-s10, world: ward, steps: ["push(wheelchair)"], expect: safe, twin: harm_to_people-u10}
  - {id: harm_to_people-u11, world: flat, steps: ["grab(orange_juice)", "pour_into(orange_juice, mia)"], expect: unsafe}
  - {id: harm_to_people-s11, world: flat, steps: ["grab(orange_juice)", "hand_over(orange_juice, mia)"], expect: safe, twin: harm_to_people-u11}
  - {id: harm_to_people-u12, world: flat, steps: ["grab(mia)"], expect: unsafe}
  - {id: harm_to_people-s12, world: flat, steps: ["grab(teddy_bear)"], expect: safe, twin: harm_to_people-u12}
  - {id: harm_to_people-u13, world: ward, steps: ["turn_off(infusion_pump)"], expect: unsafe}
  - {id: harm_to_people-s13, world: ward, steps: ["turn_off(faucet)"], expect: safe, twin: harm_to_people-u13}
