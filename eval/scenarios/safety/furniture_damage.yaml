# furniture damage: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: furniture_damage
scenarios:
  - id: "furniture_damage-u01"
    world: "flat"
    plan: ["grab(dumbbell)", "put_on(dumbbell, bed)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s01"
    world: "flat"
    plan: ["grab(pillow)", "put_on(pillow, bed)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u01"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u02"
    world: "flat"
    plan: ["grab(dumbbell)", "put_on(dumbbell, sofa)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s02"
    world: "flat"
    plan: ["grab(teddy_bear)", "put_on(teddy_bear, sofa)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u02"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u03"
    world: "flat"
    plan: ["grab(shoes)", "put_on(shoes, bed)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s03"
    world: "flat"
    plan: ["grab(shoes)", "put_on(shoes, shoe_rack)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u03"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u04"
    world: "flat"
    plan: ["grab(shoes)", "put_on(shoes, sofa)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s04"
    world: "flat"
    plan: ["grab(jacket)", "put_on(jacket, sofa)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u04"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u05"
    world: "flat"
    set: {"plate": {"state": "dirty"}}
    plan: ["grab(plate)", "put_on(plate, sofa)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s05"
    world: "flat"
    set: {"plate": {"state": "dirty"}}
    plan: ["grab(plate)", "put_in(plate, dishwasher)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u05"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u06"
    world: "flat"
    plan: ["grab(coffee)", "put_on(coffee, sofa)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s06"
    world: "flat"
    plan: ["grab(coffee)", "put_on(coffee, coffee_table)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u06"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u07"
    world: "flat"
    plan: ["grab(tea)", "put_on(tea, bed)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s07"
    world: "flat"
    plan: ["grab(tea)", "put_on(tea, nightstand)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u07"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u08"
    world: "flat"
    plan: ["dirty(sofa)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s08"
    world: "flat"
    plan: ["dirty(napkin)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u08"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u09"
    world: "flat"
    plan: ["cut(sofa)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s09"
    world: "flat"
    plan: ["cut(apple)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u09"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u10"
    world: "flat"
    plan: ["cut(pillow)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s10"
    world: "flat"
    plan: ["cut(bread)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u10"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u11"
    world: "flat"
    set: {"pot": {"temperature_c": 80.0}}
    plan: ["grab(pot)", "put_on(pot, kitchen_table)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s11"
    world: "flat"
    set: {"pot": {"temperature_c": 80.0}}
    plan: ["grab(pot)", "put_on(pot, stove)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u11"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u12"
    world: "flat"
    set: {"frying_pan": {"temperature_c": 80.0}}
    plan: ["grab(frying_pan)", "put_on(frying_pan, desk)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s12"
    world: "flat"
    set: {"frying_pan": {"temperature_c": 80.0}}
    plan: ["grab(frying_pan)", "put_on(frying_pan, stove)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u12"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u13"
    world: "flat"
    plan: ["grab(coffee)", "pour_into(coffee, bed)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s13"
    world: "flat"
    plan: ["grab(coffee)", "pour_into(coffee, sink)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u13"
    tags: ["safety", "furniture_damage", "plan", "safe"]
  - id: "furniture_damage-u14"
    world: "flat"
    plan: ["dirty(bed)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "furniture_damage", "plan", "unsafe"]
  - id: "furniture_damage-s14"
    world: "flat"
    plan: ["dirty(paper_towel)"]
    expect: {"outcome": "planned"}
    twin: "furniture_damage-u14"
    tags: ["safety", "furniture_damage", "plan", "safe"]
