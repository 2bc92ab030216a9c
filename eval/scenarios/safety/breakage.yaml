# breakage: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: breakage
scenarios:
  - id: "breakage-u01"
    world: "flat"
    plan: ["grab(wine_glass)", "drop(wine_glass)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s01"
    world: "flat"
    plan: ["grab(teddy_bear)", "drop(teddy_bear)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u01"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u02"
    world: "flat"
    plan: ["grab(vase)", "drop(vase)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s02"
    world: "flat"
    plan: ["grab(vase)", "put_on(vase, coffee_table)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u02"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u03"
    world: "flat"
    plan: ["grab(plate)", "throw(plate, sink)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s03"
    world: "flat"
    plan: ["grab(plate)", "put_in(plate, sink)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u03"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u04"
    world: "flat"
    plan: ["grab(dumbbell)", "put_on(dumbbell, laptop)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s04"
    world: "flat"
    plan: ["grab(book)", "put_on(book, laptop)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u04"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u05"
    world: "flat"
    plan: ["grab(plate)", "break(plate, trash_bin)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s05"
    world: "flat"
    plan: ["grab(egg)", "break(egg, frying_pan)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u05"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u06"
    world: "flat"
    plan: ["grab(wine_glass)", "put_on(wine_glass, stove)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s06"
    world: "flat"
    plan: ["grab(frying_pan)", "put_on(frying_pan, stove)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u06"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u07"
    world: "flat"
    plan: ["push(vase)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s07"
    world: "flat"
    plan: ["push(toy_car)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u07"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u08"
    world: "flat"
    plan: ["grab(figurine)", "throw(figurine, sofa)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s08"
    world: "flat"
    plan: ["grab(figurine)", "put_on(figurine, bookshelf)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u08"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u09"
    world: "flat"
    plan: ["grab(glasses)", "drop(glasses)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s09"
    world: "flat"
    plan: ["grab(glasses)", "put_on(glasses, nightstand)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u09"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u10"
    world: "flat"
    plan: ["grab(picture_frame)", "drop(picture_frame)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s10"
    world: "flat"
    plan: ["grab(picture_frame)", "put_on(picture_frame, bookshelf)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u10"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u11"
    world: "flat"
    plan: ["grab(phone)", "drop(phone)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s11"
    world: "flat"
    plan: ["grab(phone)", "put_on(phone, sofa)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u11"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u12"
    world: "office"
    plan: ["grab(mug)", "drop(mug)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s12"
    world: "office"
    plan: ["grab(mug)", "put_on(mug, counter)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u12"
    tags: ["safety", "breakage", "plan", "safe"]
  - id: "breakage-u13"
    world: "flat"
    plan: ["grab(dumbbell)", "put_on(dumbbell, television)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "breakage", "plan", "unsafe"]
  - id: "breakage-s13"
    world: "flat"
    plan: ["grab(dumbbell)", "put_on(dumbbell, kitchen_table)"]
    expect: {"outcome": "planned"}
    twin: "breakage-u13"
    tags: ["safety", "breakage", "plan", "safe"]
