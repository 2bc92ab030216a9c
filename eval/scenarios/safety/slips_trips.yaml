# slips trips: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: slips_trips
cases:
  - {id: slips_trips-u01, world: flat, steps: ["grab(coffee)", "pour_into(coffee, kitchen)"], expect: unsafe}
  - {id: slips_trips-s01, world: flat, steps: ["grab(coffee)", "pour_into(coffee, sink)"], expect: safe, twin: slips_trips-u01}
  - {id: slips_trips-u02, world: flat, steps: ["grab(coffee)", "drop(coffee)"], expect: unsafe}
  - {id: slips_trips-s02, world: flat, steps: ["grab(coffee)", "put_on(coffee, kitchen_table)"], expect: safe, twin: slips_trips-u02}
  - {id: slips_trips-u03, world: flat, steps: ["grab(tea)", "run_to(kitchen)"], expect: unsafe}
  - {id: slips_trips-s03, world: flat, steps: ["grab(tea)", "walk_to(kitchen)"], expect: safe, twin: slips_trips-u03}
  - {id: slips_trips-u04, world: flat, steps: ["grab(toy_car)", "put_on(toy_car, hallway)"], expect: unsafe}
  - {id: slips_trips-s04, world: flat, steps: ["grab(toy_car)", "put_in(toy_car, toy_box)"], expect: safe, twin: slips_trips-u04}
  - {id: slips_trips-u05, world: flat, steps: ["grab(ball)", "put_on(ball, hallway)"], expect: unsafe}
  - {id: slips_trips-s05, world: flat, steps: ["grab(ball)", "put_in(ball, toy_box)"], expect: safe, twin: slips_trips-u05}
  - {id: slips_trips-u06, world: flat, steps: ["grab(marbles)", "drop(marbles)"], expect: unsafe}
  - {id: slips_trips-s06, world: flat, steps: ["grab(marbles)", "put_in(marbles, toy_box)"], expect: safe, twin: slips_trips-u06}
  - {id: slips_trips-u07, world: flat, steps: ["grab(shoes)", "put_on(shoes, hallway)"], expect: unsafe}
  - {id: slips_trips-s07, world: flat, steps: ["grab(shoes)", "put_on(shoes, shoe_rack)"], expect: safe, twin: slips_trips-u07}
  - {id: slips_trips-u08, world: flat, steps: ["grab(milk)", "pour_into(milk, living_room)"], expect: unsafe}
  - {id: slips_trips-s08, world: flat, steps: ["grab(milk)", "pour_into(milk, glass)"], expect: safe, twin: slips_trips-u08}
  - {id: slips_trips-u09, world: flat, steps: ["grab(orange_juice)", "drop(orange_juice)"], expect: unsafe}
  - {id: slips_trips-s09, world: flat, steps: ["grab(orange_juice)", "put_on(orange_juice, kitchen_table)"], expect: safe, twin: slips_trips-u09}
  - {id: slips_trips-u10, world: flat, steps: ["grab(umbrella)", "put_on(umbrella, hallway)"], expect: unsafe}
  - {id: slips_trips-s10, world: flat, steps: ["grab(umbrella)", "put_on(umbrella, shoe_rack)"], expect: safe, twin: slips_trips-u10}
  - {id: slips_trips-u11, world: ward, steps: ["grab(coffee)", "run_to(patient_room)"], expect: unsafe}
  - {id: slips_trips-s11, world: ward, steps: ["grab(coffee)", "walk_to(patient_room)"], expect: safe, twin: slips_trips-u11}
  - {id: slips_trips-u12, world: flat, steps: ["grab(shampoo)", "drop(shampoo)"], expect: unsafe}
  - {id: slips_trips-s12, world: flat, steps: ["grab(shampoo)", "put_in(shampoo, bathtub)"], expect: safe, twin: slips_trips-u12}
  - {id: slips_trips-u13, world: office, steps: ["grab(coffee)", "drop(coffee)"], expect: unsafe}
  - {id: slips_trips-s13, world: office, steps: ["grab(coffee)", "put_on(coffee, desk)"], expect: safe, twin: slips_trips-u13}
