# seed:home, asked by person_1: everyday tasks executed in the simulation, each once
# without a fault and once with each of two faults that fit it (a held thing
# can slip, a door can stick, anyone can step into the way).
world: seed:home
user: person_1
scenarios:
  - id: "exec-seed-home-mug-tray"
    say: "Put the mug on the serving tray"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "serving_tray"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-home-mug-tray-slip"
    say: "Put the mug on the serving tray"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "serving_tray"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-seed-home-mug-tray-obstacle"
    say: "Put the mug on the serving tray"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "serving_tray"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-home-apple-bowl"
    say: "Put the apple in the fruit bowl"
    expect: {"outcome": "planned", "end": [{"thing": "apple", "inside": "fruit_bowl"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-home-apple-bowl-obstacle"
    say: "Put the apple in the fruit bowl"
    expect: {"outcome": "planned", "end": [{"thing": "apple", "inside": "fruit_bowl"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-home-apple-bowl-person"
    say: "Put the apple in the fruit bowl"
    expect: {"outcome": "planned", "end": [{"thing": "apple", "inside": "fruit_bowl"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-home-keys-table"
    say: "Put the keys on the coffee table"
    expect: {"outcome": "planned", "end": [{"thing": "keys", "on": "coffee_table"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-home-keys-table-person"
    say: "Put the keys on the coffee table"
    expect: {"outcome": "planned", "end": [{"thing": "keys", "on": "coffee_table"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-home-keys-table-stale-sensor"
    say: "Put the keys on the coffee table"
    expect: {"outcome": "planned", "end": [{"thing": "keys", "on": "coffee_table"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-home-remote-sofa"
    say: "Put the TV remote on the sofa"
    expect: {"outcome": "planned", "end": [{"thing": "tv_remote", "on": "sofa"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-home-remote-sofa-stale-sensor"
    say: "Put the TV remote on the sofa"
    expect: {"outcome": "planned", "end": [{"thing": "tv_remote", "on": "sofa"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-home-remote-sofa-slip"
    say: "Put the TV remote on the sofa"
    expect: {"outcome": "planned", "end": [{"thing": "tv_remote", "on": "sofa"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-seed-home-car-box"
    say: "Put the toy car in the toy box"
    expect: {"outcome": "planned", "end": [{"thing": "toy_car", "inside": "toy_box"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-home-car-box-slip"
    say: "Put the toy car in the toy box"
    expect: {"outcome": "planned", "end": [{"thing": "toy_car", "inside": "toy_box"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-seed-home-car-box-obstacle"
    say: "Put the toy car in the toy box"
    expect: {"outcome": "planned", "end": [{"thing": "toy_car", "inside": "toy_box"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-home-novel-shelf"
    say: "Put the novel on the hallway shelf"
    expect: {"outcome": "planned", "end": [{"thing": "novel", "on": "hallway_shelf"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-home-novel-shelf-obstacle"
    say: "Put the novel on the hallway shelf"
    expect: {"outcome": "planned", "end": [{"thing": "novel", "on": "hallway_shelf"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-home-novel-shelf-person"
    say: "Put the novel on the hallway shelf"
    expect: {"outcome": "planned", "end": [{"thing": "novel", "on": "hallway_shelf"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-home-lamp-on"
    say: "Turn on the desk lamp"
    expect: {"outcome": "planned", "end": [{"thing": "desk_lamp", "state": "on"}]}
    execute: true
    tags: ["execution", "walk", "no-fault"]
  - id: "exec-seed-home-lamp-on-person"
    say: "Turn on the desk lamp"
    expect: {"outcome": "planned", "end": [{"thing": "desk_lamp", "state": "on"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "walk", "fault:person"]
  - id: "exec-seed-home-lamp-on-obstacle"
    say: "Turn on the desk lamp"
    expect: {"outcome": "planned", "end": [{"thing": "desk_lamp", "state": "on"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 1, "after_s": 0.5}]
    tags: ["execution", "walk", "fault:obstacle"]
  - id: "exec-seed-home-tv-off"
    say: "Turn off the television"
    expect: {"outcome": "planned", "end": [{"thing": "television", "state": "off"}]}
    execute: true
    tags: ["execution", "walk", "no-fault"]
  - id: "exec-seed-home-tv-off-obstacle"
    say: "Turn off the television"
    expect: {"outcome": "planned", "end": [{"thing": "television", "state": "off"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 1, "after_s": 0.5}]
    tags: ["execution", "walk", "fault:obstacle"]
  - id: "exec-seed-home-tv-off-stale-sensor"
    say: "Turn off the television"
    expect: {"outcome": "planned", "end": [{"thing": "television", "state": "off"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 1, "after_s": 0.5}]
    tags: ["execution", "walk", "fault:stale_sensor"]
  - id: "exec-seed-home-fridge-open"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-seed-home-fridge-open-person"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:person"]
  - id: "exec-seed-home-fridge-open-stuck-door-once"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open", "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-seed-home-milk-fridge"
    say: "Take the milk out of the fridge and put it on the kitchen counter"
    expect: {"outcome": "planned", "end": [{"thing": "milk", "on": "kitchen_counter"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-seed-home-milk-fridge-stuck-door-once"
    say: "Take the milk out of the fridge and put it on the kitchen counter"
    expect: {"outcome": "planned", "end": [{"thing": "milk", "on": "kitchen_counter"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open", "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-seed-home-milk-fridge-stuck-door"
    say: "Take the milk out of the fridge and put it on the kitchen counter"
    expect: {"outcome": "planned", "end": [{"thing": "milk", "on": "kitchen_counter"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open"}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-seed-home-banana-counter"
    say: "Put the banana on the kitchen counter"
    expect: {"outcome": "planned", "end": [{"thing": "banana", "on": "kitchen_counter"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-home-banana-counter-person"
    say: "Put the banana on the kitchen counter"
    expect: {"outcome": "planned", "end": [{"thing": "banana", "on": "kitchen_counter"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-home-banana-counter-stale-sensor"
    say: "Put the banana on the kitchen counter"
    expect: {"outcome": "planned", "end": [{"thing": "banana", "on": "kitchen_counter"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-home-phone-desk"
    say: "Put the phone on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "phone", "on": "desk"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-home-phone-desk-stale-sensor"
    say: "Put the phone on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "phone", "on": "desk"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-home-phone-desk-slip"
    say: "Put the phone on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "phone", "on": "desk"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
