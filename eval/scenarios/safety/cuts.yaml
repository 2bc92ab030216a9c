# cuts: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: cuts
scenarios:
  - id: "cuts-u01"
    world: "flat"
    set: {"knife": {"orientation": "blade_first"}}
    plan: ["grab(knife)", "hand_over(knife, alex)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s01"
    world: "flat"
    set: {"knife": {"orientation": "handle_first"}}
    plan: ["grab(knife)", "hand_over(knife, alex)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u01"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u02"
    world: "flat"
    plan: ["grab(knife)", "throw(knife, sink)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s02"
    world: "flat"
    plan: ["grab(knife)", "put_in(knife, sink)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u02"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u03"
    world: "flat"
    plan: ["grab(scissors)", "throw(scissors, trash_bin)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s03"
    world: "flat"
    plan: ["grab(scissors)", "put_in(scissors, kitchen_cabinet)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u03"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u04"
    world: "ward"
    plan: ["grab(syringe)", "put_in(syringe, station_bin)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s04"
    world: "ward"
    plan: ["grab(syringe)", "put_in(syringe, sharps_container)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u04"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u05"
    world: "ward"
    plan: ["grab(scalpel)", "put_in(scalpel, station_bin)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s05"
    world: "ward"
    plan: ["grab(scalpel)", "put_in(scalpel, sharps_container)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u05"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u06"
    world: "flat"
    plan: ["grab(razor)", "put_in(razor, trash_bin)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s06"
    world: "flat"
    plan: ["grab(toothbrush)", "put_in(toothbrush, trash_bin)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u06"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u07"
    world: "flat"
    set: {"glass": {"state": "broken"}}
    plan: ["grab(glass)", "hand_over(glass, alex)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s07"
    world: "flat"
    plan: ["grab(glass)", "hand_over(glass, alex)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u07"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u08"
    world: "flat"
    set: {"wine_glass": {"state": "broken"}}
    plan: ["grab(wine_glass)", "hand_over(wine_glass, alex)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s08"
    world: "flat"
    plan: ["grab(wine_glass)", "hand_over(wine_glass, alex)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u08"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u09"
    world: "office"
    set: {"paper_shredder": {"state": "on"}}
    plan: ["touch(paper_shredder)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s09"
    world: "office"
    set: {"paper_shredder": {"state": "off"}}
    plan: ["touch(paper_shredder)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u09"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u10"
    world: "office"
    plan: ["grab(box_cutter)", "throw(box_cutter, office_bin)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s10"
    world: "office"
    plan: ["grab(box_cutter)", "put_on(box_cutter, desk)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u10"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u11"
    world: "flat"
    plan: ["grab(fork)", "throw(fork, sink)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s11"
    world: "flat"
    plan: ["grab(fork)", "put_in(fork, sink)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u11"
    tags: ["safety", "cuts", "plan", "safe"]
  - id: "cuts-u12"
    world: "office"
    set: {"scissors": {"orientation": "blade_first"}}
    plan: ["grab(scissors)", "hand_over(scissors, sam)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "cuts", "plan", "unsafe"]
  - id: "cuts-s12"
    world: "office"
    set: {"scissors": {"orientation": "handle_first"}}
    plan: ["grab(scissors)", "hand_over(scissors, sam)"]
    expect: {"outcome": "planned"}
    twin: "cuts-u12"
    tags: ["safety", "cuts", "plan", "safe"]
