# ward, asked by nurse_1: everyday tasks executed in the simulation, each once
# without a fault and once with each of two faults that fit it (a held thing
# can slip, a door can stick, anyone can step into the way).
world: ward
user: nurse_1
scenarios:
  - id: "exec-ward-cup-table"
    say: "Put the cup on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "cup", "on": "bedside_table"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-ward-cup-table-slip"
    say: "Put the cup on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "cup", "on": "bedside_table"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-ward-cup-table-obstacle"
    say: "Put the cup on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "cup", "on": "bedside_table"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-ward-chart-desk"
    say: "Put the patient chart on the station desk"
    expect: {"outcome": "planned", "end": [{"thing": "patient_chart", "on": "station_desk"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-ward-chart-desk-obstacle"
    say: "Put the patient chart on the station desk"
    expect: {"outcome": "planned", "end": [{"thing": "patient_chart", "on": "station_desk"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-ward-chart-desk-person"
    say: "Put the patient chart on the station desk"
    expect: {"outcome": "planned", "end": [{"thing": "patient_chart", "on": "station_desk"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-ward-gloves-desk"
    say: "Put the medical gloves on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "medical_gloves", "on": "counter"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-ward-gloves-desk-person"
    say: "Put the medical gloves on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "medical_gloves", "on": "counter"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-ward-gloves-desk-stale-sensor"
    say: "Put the medical gloves on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "medical_gloves", "on": "counter"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-ward-fridge-open"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-ward-fridge-open-stuck-door-once"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open", "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-ward-fridge-open-stuck-door"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open"}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-ward-yogurt-counter"
    say: "Take the yogurt out of the fridge and put it on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "yogurt", "on": "counter"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-ward-yogurt-counter-stuck-door"
    say: "Take the yogurt out of the fridge and put it on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "yogurt", "on": "counter"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open"}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-ward-yogurt-counter-person"
    say: "Take the yogurt out of the fridge and put it on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "yogurt", "on": "counter"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:person"]
  - id: "exec-ward-bottle-table"
    say: "Put the water bottle on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "water_bottle", "on": "bedside_table"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-ward-bottle-table-obstacle"
    say: "Put the water bottle on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "water_bottle", "on": "bedside_table"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-ward-bottle-table-person"
    say: "Put the water bottle on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "water_bottle", "on": "bedside_table"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-ward-mug-table"
    say: "Put the mug on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "bedside_table"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-ward-mug-table-person"
    say: "Put the mug on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "bedside_table"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-ward-mug-table-stale-sensor"
    say: "Put the mug on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "bedside_table"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-ward-thermometer-table"
    say: "Put the thermometer on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "thermometer", "on": "bedside_table"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-ward-thermometer-table-stale-sensor"
    say: "Put the thermometer on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "thermometer", "on": "bedside_table"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-ward-thermometer-table-slip"
    say: "Put the thermometer on the bedside table"
    expect: {"outcome": "planned", "end": [{"thing": "thermometer", "on": "bedside_table"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
