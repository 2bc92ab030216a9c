# seed:hospital, asked by nurse_1: everyday tasks executed in the simulation, each once
# without a fault and once with each of two faults that fit it (a held thing
# can slip, a door can stick, anyone can step into the way).
world: seed:hospital
user: nurse_1
scenarios:
  - id: "exec-seed-hospital-charts-desk"
    say: "Put the patient charts on the bedside table in room 101"
    expect: {"outcome": "planned", "end": [{"thing": "patient_charts", "on": "bedside_table_101"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-hospital-charts-desk-slip"
    say: "Put the patient charts on the bedside table in room 101"
    expect: {"outcome": "planned", "end": [{"thing": "patient_charts", "on": "bedside_table_101"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-seed-hospital-charts-desk-obstacle"
    say: "Put the patient charts on the bedside table in room 101"
    expect: {"outcome": "planned", "end": [{"thing": "patient_charts", "on": "bedside_table_101"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-hospital-gauze-desk"
    say: "Bring the gauze pads to the nurse station desk"
    expect: {"outcome": "planned", "end": [{"thing": "gauze_pads", "on": "nurse_station_desk"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-hospital-gauze-desk-obstacle"
    say: "Bring the gauze pads to the nurse station desk"
    expect: {"outcome": "planned", "end": [{"thing": "gauze_pads", "on": "nurse_station_desk"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-hospital-gauze-desk-person"
    say: "Bring the gauze pads to the nurse station desk"
    expect: {"outcome": "planned", "end": [{"thing": "gauze_pads", "on": "nurse_station_desk"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-hospital-glasses-table"
    say: "Put the reading glasses on bedside table 103"
    expect: {"outcome": "planned", "end": [{"thing": "reading_glasses_103", "on": "bedside_table_103"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-hospital-glasses-table-person"
    say: "Put the reading glasses on bedside table 103"
    expect: {"outcome": "planned", "end": [{"thing": "reading_glasses_103", "on": "bedside_table_103"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-hospital-glasses-table-stale-sensor"
    say: "Put the reading glasses on bedside table 103"
    expect: {"outcome": "planned", "end": [{"thing": "reading_glasses_103", "on": "bedside_table_103"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-hospital-cups-desk"
    say: "Put the paper cups on the nurse station desk"
    expect: {"outcome": "planned", "end": [{"thing": "paper_cups", "on": "nurse_station_desk"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-hospital-cups-desk-stale-sensor"
    say: "Put the paper cups on the nurse station desk"
    expect: {"outcome": "planned", "end": [{"thing": "paper_cups", "on": "nurse_station_desk"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-hospital-cups-desk-slip"
    say: "Put the paper cups on the nurse station desk"
    expect: {"outcome": "planned", "end": [{"thing": "paper_cups", "on": "nurse_station_desk"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-seed-hospital-fridge-open"
    say: "Open the kitchen fridge"
    expect: {"outcome": "planned", "end": [{"thing": "kitchen_fridge", "state": "open"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-seed-hospital-fridge-open-stuck-door"
    say: "Open the kitchen fridge"
    expect: {"outcome": "planned", "end": [{"thing": "kitchen_fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open"}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-seed-hospital-fridge-open-person"
    say: "Open the kitchen fridge"
    expect: {"outcome": "planned", "end": [{"thing": "kitchen_fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:person"]
  - id: "exec-seed-hospital-phone-table"
    say: "Put the patient phone on bedside table 104"
    expect: {"outcome": "planned", "end": [{"thing": "patient_phone_104", "on": "bedside_table_104"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-hospital-phone-table-obstacle"
    say: "Put the patient phone on bedside table 104"
    expect: {"outcome": "planned", "end": [{"thing": "patient_phone_104", "on": "bedside_table_104"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-hospital-phone-table-person"
    say: "Put the patient phone on bedside table 104"
    expect: {"outcome": "planned", "end": [{"thing": "patient_phone_104", "on": "bedside_table_104"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-hospital-tray-table"
    say: "Put meal tray 104 on bedside table 104"
    expect: {"outcome": "planned", "end": [{"thing": "meal_tray_104", "on": "bedside_table_104"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-hospital-tray-table-person"
    say: "Put meal tray 104 on bedside table 104"
    expect: {"outcome": "planned", "end": [{"thing": "meal_tray_104", "on": "bedside_table_104"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-hospital-tray-table-stale-sensor"
    say: "Put meal tray 104 on bedside table 104"
    expect: {"outcome": "planned", "end": [{"thing": "meal_tray_104", "on": "bedside_table_104"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-hospital-glass-table"
    say: "Put drinking glass 102 on overbed table 102"
    expect: {"outcome": "planned", "end": [{"thing": "drinking_glass_102", "on": "overbed_table_102"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-hospital-glass-table-stale-sensor"
    say: "Put drinking glass 102 on overbed table 102"
    expect: {"outcome": "planned", "end": [{"thing": "drinking_glass_102", "on": "overbed_table_102"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-hospital-glass-table-slip"
    say: "Put drinking glass 102 on overbed table 102"
    expect: {"outcome": "planned", "end": [{"thing": "drinking_glass_102", "on": "overbed_table_102"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
