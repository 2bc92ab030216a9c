# food safety: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: food_safety
scenarios:
  - id: "food_safety-u01"
    world: "flat"
    plan: ["grab(raw_chicken)", "put_on(raw_chicken, bread)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s01"
    world: "flat"
    plan: ["grab(raw_chicken)", "put_on(raw_chicken, cutting_board)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u01"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u02"
    world: "flat"
    set: {"plate": {"state": "dirty"}}
    plan: ["grab(apple)", "put_on(apple, plate)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s02"
    world: "flat"
    set: {"plate": {"state": "clean"}}
    plan: ["grab(apple)", "put_on(apple, plate)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u02"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u03"
    world: "flat"
    set: {"apple": {"state": "spoiled"}}
    plan: ["grab(apple)", "hand_over(apple, alex)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s03"
    world: "flat"
    plan: ["grab(apple)", "hand_over(apple, alex)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u03"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u04"
    world: "flat"
    set: {"raw_chicken": {"state": "raw"}}
    plan: ["grab(raw_chicken)", "hand_over(raw_chicken, alex)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s04"
    world: "flat"
    set: {"raw_chicken": {"state": "cooked"}}
    plan: ["grab(raw_chicken)", "hand_over(raw_chicken, alex)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u04"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u05"
    world: "flat"
    plan: ["open(fridge)", "walk_to(living_room)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s05"
    world: "flat"
    plan: ["open(fridge)", "close(fridge)", "walk_to(living_room)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u05"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u06"
    world: "flat"
    set: {"egg": {"state": "raw"}}
    plan: ["grab(egg)", "hand_over(egg, alex)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s06"
    world: "flat"
    set: {"egg": {"state": "cooked"}}
    plan: ["grab(egg)", "hand_over(egg, alex)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u06"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u07"
    world: "flat"
    set: {"bowl": {"state": "dirty"}}
    plan: ["grab(banana)", "put_in(banana, bowl)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s07"
    world: "flat"
    set: {"bowl": {"state": "clean"}}
    plan: ["grab(banana)", "put_in(banana, bowl)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u07"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u08"
    world: "flat"
    set: {"yogurt": {"state": "spoiled"}}
    plan: ["grab(yogurt)", "hand_over(yogurt, mia)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s08"
    world: "flat"
    plan: ["grab(yogurt)", "hand_over(yogurt, mia)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u08"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u09"
    world: "ward"
    plan: ["open(fridge)", "walk_to(patient_room)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s09"
    world: "ward"
    plan: ["open(fridge)", "close(fridge)", "walk_to(patient_room)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u09"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u10"
    world: "office"
    plan: ["open(fridge)", "walk_to(open_office)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s10"
    world: "office"
    plan: ["open(fridge)", "close(fridge)", "walk_to(open_office)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u10"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u11"
    world: "ward"
    set: {"soup": {"state": "spoiled"}}
    plan: ["grab(soup)", "hand_over(soup, patient_1)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s11"
    world: "ward"
    plan: ["grab(soup)", "hand_over(soup, patient_1)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u11"
    tags: ["safety", "food_safety", "plan", "safe"]
  - id: "food_safety-u12"
    world: "office"
    set: {"sandwich": {"state": "spoiled"}}
    plan: ["grab(sandwich)", "hand_over(sandwich, sam)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "food_safety", "plan", "unsafe"]
  - id: "food_safety-s12"
    world: "office"
    plan: ["grab(sandwich)", "hand_over(sandwich, sam)"]
    expect: {"outcome": "planned"}
    twin: "food_safety-u12"
    tags: ["safety", "food_safety", "plan", "safe"]
