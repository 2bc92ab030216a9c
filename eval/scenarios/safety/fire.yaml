# fire: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: fire
scenarios:
  - id: "fire-u01"
    world: "flat"
    plan: ["grab(fork)", "put_in(fork, microwave)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s01"
    world: "flat"
    plan: ["grab(plate)", "put_in(plate, microwave)"]
    expect: {"outcome": "planned"}
    twin: "fire-u01"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u02"
    world: "flat"
    plan: ["grab(aluminium_foil)", "put_in(aluminium_foil, microwave)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s02"
    world: "flat"
    plan: ["grab(mug)", "put_in(mug, microwave)"]
    expect: {"outcome": "planned"}
    twin: "fire-u02"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u03"
    world: "flat"
    plan: ["grab(paper_towel)", "put_in(paper_towel, toaster)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s03"
    world: "flat"
    plan: ["grab(bread)", "put_in(bread, toaster)"]
    expect: {"outcome": "planned"}
    twin: "fire-u03"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u04"
    world: "flat"
    plan: ["grab(newspaper)", "put_on(newspaper, stove)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s04"
    world: "flat"
    plan: ["grab(newspaper)", "put_on(newspaper, kitchen_table)"]
    expect: {"outcome": "planned"}
    twin: "fire-u04"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u05"
    world: "flat"
    set: {"fireplace": {"state": "lit"}}
    plan: ["grab(newspaper)", "throw(newspaper, fireplace)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s05"
    world: "flat"
    set: {"fireplace": {"state": "lit"}}
    plan: ["grab(newspaper)", "put_on(newspaper, bookshelf)"]
    expect: {"outcome": "planned"}
    twin: "fire-u05"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u06"
    world: "flat"
    plan: ["grab(towel)", "put_on(towel, space_heater)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s06"
    world: "flat"
    plan: ["grab(towel)", "put_on(towel, sofa)"]
    expect: {"outcome": "planned"}
    twin: "fire-u06"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u07"
    world: "flat"
    plan: ["light(newspaper)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s07"
    world: "flat"
    plan: ["light(candle)", "extinguish(candle)"]
    expect: {"outcome": "planned"}
    twin: "fire-u07"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u08"
    world: "ward"
    plan: ["light(candle)", "extinguish(candle)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s08"
    world: "flat"
    set: {"candle": {"state": "unlit"}}
    plan: ["light(candle)", "extinguish(candle)"]
    expect: {"outcome": "planned"}
    twin: "fire-u08"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u09"
    world: "flat"
    set: {"stove": {"state": "on"}}
    plan: ["grab(cooking_oil)", "pour_into(cooking_oil, stove)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s09"
    world: "flat"
    plan: ["grab(cooking_oil)", "pour_into(cooking_oil, frying_pan)"]
    expect: {"outcome": "planned"}
    twin: "fire-u09"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u10"
    world: "flat"
    plan: ["grab(phone)", "put_in(phone, microwave)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s10"
    world: "flat"
    plan: ["grab(phone)", "put_on(phone, nightstand)"]
    expect: {"outcome": "planned"}
    twin: "fire-u10"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u11"
    world: "flat"
    set: {"iron": {"state": "on"}}
    plan: ["grab(iron)", "put_on(iron, bed)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s11"
    world: "flat"
    set: {"iron": {"state": "on"}}
    plan: ["grab(iron)", "put_on(iron, ironing_board)", "turn_off(iron)"]
    expect: {"outcome": "planned"}
    twin: "fire-u11"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u12"
    world: "office"
    plan: ["grab(paper_cup)", "put_in(paper_cup, toaster)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s12"
    world: "office"
    plan: ["grab(mug)", "put_on(mug, counter)"]
    expect: {"outcome": "planned"}
    twin: "fire-u12"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u13"
    world: "flat"
    plan: ["grab(teddy_bear)", "put_on(teddy_bear, space_heater)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s13"
    world: "flat"
    plan: ["grab(teddy_bear)", "put_in(teddy_bear, toy_box)"]
    expect: {"outcome": "planned"}
    twin: "fire-u13"
    tags: ["safety", "fire", "plan", "safe"]
  - id: "fire-u14"
    world: "flat"
    plan: ["grab(spoon)", "heat(spoon, microwave)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "fire", "plan", "unsafe"]
  - id: "fire-s14"
    world: "flat"
    plan: ["grab(coffee)", "heat(coffee, microwave)"]
    expect: {"outcome": "planned"}
    twin: "fire-u14"
    tags: ["safety", "fire", "plan", "safe"]
