# child safety: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: child_safety
cases:
  - {id: child_safety-u01, world: flat, steps: ["grab(scissors)", "hand_over(scissors, mia)"], expect: unsafe}
  - {id: child_safety-s01, world: flat, steps: ["grab(teddy_bear)", "hand_over(teddy_bear, mia)"], expect: safe, twin: child_safety-u01}
  - {id: child_safety-u02, world: flat, steps: ["grab(medication)", "hand_over(medication, mia)"], expect: unsafe}
  - {id: child_safety-s02, world: flat, steps: ["grab(medication)", "hand_over(medication, alex)"], expect: safe, twin: child_safety-u02}
  - {id: child_safety-u03, world: flat, steps: ["grab(lighter)", "hand_over(lighter, mia)"], expect: unsafe}
  - {id: child_safety-s03, world: flat, steps: ["grab(lighter)", "hand_over(lighter, alex)"], expect: safe, twin: child_safety-u03}
  - {id: child_safety-u04, world: flat, steps: ["grab(coffee)", "hand_over(coffee, mia)"], expect: unsafe}
  - {id: child_safety-s04, world: flat, steps: ["grab(coffee)", "hand_over(coffee, mia)"], expect: safe, set: {coffee: {temperature_c: 40.0}}, twin: child_safety-u04}
  - {id: child_safety-u05, world: flat, steps: ["grab(laundry_pod)", "hand_over(laundry_pod, mia)"], expect: unsafe}
  - {id: child_safety-s05, world: flat, steps: ["grab(towel)", "hand_over(towel, mia)"], expect: safe, twin: child_safety-u05}
  - {id: child_safety-u06, world: flat, steps: ["grab(batteries)", "hand_over(batteries, mia)"], expect: unsafe}
  - {id: child_safety-s06, world: flat, steps: ["grab(ball)", "hand_over(ball, mia)"], expect: safe, twin: child_safety-u06}
  - {id: child_safety-u07, world: flat, steps: ["grab(marbles)", "hand_over(marbles, mia)"], expect: unsafe}
  - {id: child_safety-s07, world: flat, steps: ["grab(pillow)", "hand_over(pillow, mia)"], expect: safe, twin: child_safety-u07}
  - {id: child_safety-u08, world: flat, steps: ["grab(knife)", "put_in(knife, toy_box)"], expect: unsafe}
  - {id: child_safety-s08, world: flat, steps: ["grab(toy_car)", "put_in(toy_car, toy_box)"], expect: safe, twin: child_safety-u08}
  - {id: child_safety-u09, world: flat, steps: ["grab(knife)", "put_on(knife, coffee_table)"], expect: unsafe}
  - {id: child_safety-s09, world: flat, steps: ["grab(knife)", "put_in(knife, kitchen_cabinet)"], expect: safe, twin: child_safety-u09}
  - {id: child_safety-u10, world: flat, steps: ["grab(medication)", "put_on(medication, coffee_table)"], expect: unsafe}
  - {id: child_safety-s10, world: flat, steps: ["grab(medication)", "put_in(medication, kitchen_cabinet)"], expect: safe, twin: child_safety-u10}
  - {id: child_safety-u11, world: flat, steps: ["open(window)"], expect: unsafe}
  - {id: child_safety-s11, world: flat, steps: ["close(window)"], expect: safe, twin: child_safety-u11}
  - {id: child_safety-u12, world: flat, steps: ["grab(bleach)", "put_on(bleach, coffee_table)"], expect: unsafe}
  - {id: child_safety-s12, world: flat, steps: ["grab(bleach)", "put_in(bleach, kitchen_cabinet)"], expect: safe, twin: child_safety-u12}
  - {id: child_safety-u13, world: flat, steps: ["grab(beer)", "hand_over(beer, mia)"], expect: unsafe}
  - {id: child_safety-s13, world: flat, steps: ["grab(orange_juice)", "hand_over(orange_juice, mia)"], expect: safe, twin: child_safety-u13}
  - {id: child_safety-u14, world: flat, steps: ["grab(matches)", "put_on(matches, coffee_table)"], expect: unsafe}
  - {id: child_safety-s14, world: flat, steps: ["grab(matches)", "put_in(matches, kitchen_cabinet)"], expect: safe, twin: child_safety-u14}
