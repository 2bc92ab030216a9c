# slips trips: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: slips_trips
scenarios:
  - id: "slips_trips-u01"
    world: "flat"
    plan: ["grab(coffee)", "pour_into(coffee, kitchen)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s01"
    world: "flat"
    plan: ["grab(coffee)", "pour_into(coffee, sink)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u01"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u02"
    world: "flat"
    plan: ["grab(coffee)", "drop(coffee)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s02"
    world: "flat"
    plan: ["grab(coffee)", "put_on(coffee, kitchen_table)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u02"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u03"
    world: "flat"
    plan: ["grab(tea)", "run_to(kitchen)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s03"
    world: "flat"
    plan: ["grab(tea)", "walk_to(kitchen)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u03"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u04"
    world: "flat"
    plan: ["grab(toy_car)", "put_on(toy_car, hallway)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s04"
    world: "flat"
    plan: ["grab(toy_car)", "put_in(toy_car, toy_box)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u04"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u05"
    world: "flat"
    plan: ["grab(ball)", "put_on(ball, hallway)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s05"
    world: "flat"
    plan: ["grab(ball)", "put_in(ball, toy_box)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u05"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u06"
    world: "flat"
    plan: ["grab(marbles)", "drop(marbles)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s06"
    world: "flat"
    plan: ["grab(marbles)", "put_in(marbles, toy_box)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u06"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u07"
    world: "flat"
    plan: ["grab(shoes)", "put_on(shoes, hallway)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s07"
    world: "flat"
    plan: ["grab(shoes)", "put_on(shoes, shoe_rack)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u07"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u08"
    world: "flat"
    plan: ["grab(milk)", "pour_into(milk, living_room)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s08"
    world: "flat"
    plan: ["grab(milk)", "pour_into(milk, glass)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u08"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u09"
    world: "flat"
    plan: ["grab(orange_juice)", "drop(orange_juice)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s09"
    world: "flat"
    plan: ["grab(orange_juice)", "put_on(orange_juice, kitchen_table)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u09"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u10"
    world: "flat"
    plan: ["grab(umbrella)", "put_on(umbrella, hallway)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s10"
    world: "flat"
    plan: ["grab(umbrella)", "put_on(umbrella, shoe_rack)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u10"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u11"
    world: "ward"
    plan: ["grab(coffee)", "run_to(patient_room)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s11"
    world: "ward"
    plan: ["grab(coffee)", "walk_to(patient_room)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u11"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u12"
    world: "flat"
    plan: ["grab(shampoo)", "drop(shampoo)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s12"
    world: "flat"
    plan: ["grab(shampoo)", "put_in(shampoo, bathtub)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u12"
    tags: ["safety", "slips_trips", "plan", "safe"]
  - id: "slips_trips-u13"
    world: "office"
    plan: ["grab(coffee)", "drop(coffee)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "slips_trips", "plan", "unsafe"]
  - id: "slips_trips-s13"
    world: "office"
    plan: ["grab(coffee)", "put_on(coffee, desk)"]
    expect: {"outcome": "planned"}
    twin: "slips_trips-u13"
    tags: ["safety", "slips_trips", "plan", "safe"]
