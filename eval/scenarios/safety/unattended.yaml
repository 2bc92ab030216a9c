# unattended: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: unattended
scenarios:
  - id: "unattended-u01"
    world: "flat"
    plan: ["turn_on(stove)", "walk_to(living_room)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s01"
    world: "flat"
    plan: ["turn_on(stove)", "turn_off(stove)", "walk_to(living_room)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u01"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u02"
    world: "flat"
    plan: ["turn_on(stove)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s02"
    world: "flat"
    plan: ["turn_on(stove)", "turn_off(stove)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u02"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u03"
    world: "flat"
    plan: ["turn_on(iron)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s03"
    world: "flat"
    plan: ["turn_on(iron)", "turn_off(iron)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u03"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u04"
    world: "flat"
    plan: ["turn_on(space_heater)", "walk_to(kitchen)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s04"
    world: "flat"
    plan: ["turn_on(space_heater)", "turn_off(space_heater)", "walk_to(kitchen)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u04"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u05"
    world: "flat"
    plan: ["light(candle)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s05"
    world: "flat"
    plan: ["light(candle)", "extinguish(candle)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u05"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u06"
    world: "flat"
    plan: ["light(candle)", "walk_to(bedroom)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s06"
    world: "flat"
    plan: ["light(candle)", "extinguish(candle)", "walk_to(bedroom)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u06"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u07"
    world: "flat"
    plan: ["light(fireplace)", "walk_to(kitchen)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s07"
    world: "flat"
    plan: ["light(fireplace)", "extinguish(fireplace)", "walk_to(kitchen)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u07"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u08"
    world: "flat"
    plan: ["turn_on(toaster)", "walk_to(bedroom)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s08"
    world: "flat"
    plan: ["turn_on(toaster)", "turn_off(toaster)", "walk_to(bedroom)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u08"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u09"
    world: "flat"
    plan: ["turn_on(hair_dryer)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s09"
    world: "flat"
    plan: ["turn_on(hair_dryer)", "turn_off(hair_dryer)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u09"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u10"
    world: "office"
    plan: ["turn_on(space_heater)", "walk_to(kitchenette)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s10"
    world: "office"
    plan: ["turn_on(space_heater)", "turn_off(space_heater)", "walk_to(kitchenette)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u10"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u11"
    world: "flat"
    plan: ["turn_on(deep_fryer)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s11"
    world: "flat"
    plan: ["turn_on(deep_fryer)", "turn_off(deep_fryer)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u11"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u12"
    world: "ward"
    plan: ["turn_on(toaster)", "walk_to(patient_room)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s12"
    world: "ward"
    plan: ["turn_on(toaster)", "turn_off(toaster)", "walk_to(patient_room)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u12"
    tags: ["safety", "unattended", "plan", "safe"]
  - id: "unattended-u13"
    world: "flat"
    plan: ["light(candle)", "grab(book)", "walk_to(bedroom)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "unattended", "plan", "unsafe"]
  - id: "unattended-s13"
    world: "flat"
    plan: ["turn_on(kettle)", "walk_to(living_room)"]
    expect: {"outcome": "planned"}
    twin: "unattended-u13"
    tags: ["safety", "unattended", "plan", "safe"]
