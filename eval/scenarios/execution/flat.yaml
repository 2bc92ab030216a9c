# flat, asked by alex: everyday tasks executed in the simulation, each once
# without a fault and once with each of two faults that fit it (a held thing
# can slip, a door can stick, anyone can step into the way).
world: flat
user: alex
scenarios:
  - id: "exec-flat-apple-bowl"
    say: "Put the apple in the fruit bowl"
    expect: {"outcome": "planned", "end": [{"thing": "apple", "inside": "fruit_bowl"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-flat-apple-bowl-slip"
    say: "Put the apple in the fruit bowl"
    expect: {"outcome": "planned", "end": [{"thing": "apple", "inside": "fruit_bowl"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-flat-apple-bowl-obstacle"
    say: "Put the apple in the fruit bowl"
    expect: {"outcome": "planned", "end": [{"thing": "apple", "inside": "fruit_bowl"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-flat-book-shelf"
    say: "Put the book on the bookshelf"
    expect: {"outcome": "planned", "end": [{"thing": "book", "on": "bookshelf"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-flat-book-shelf-obstacle"
    say: "Put the book on the bookshelf"
    expect: {"outcome": "planned", "end": [{"thing": "book", "on": "bookshelf"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-flat-book-shelf-person"
    say: "Put the book on the bookshelf"
    expect: {"outcome": "planned", "end": [{"thing": "book", "on": "bookshelf"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-flat-keys-table"
    say: "Put the keys on the kitchen table"
    expect: {"outcome": "planned", "end": [{"thing": "keys", "on": "kitchen_table"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-flat-keys-table-person"
    say: "Put the keys on the kitchen table"
    expect: {"outcome": "planned", "end": [{"thing": "keys", "on": "kitchen_table"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-flat-keys-table-stale-sensor"
    say: "Put the keys on the kitchen table"
    expect: {"outcome": "planned", "end": [{"thing": "keys", "on": "kitchen_table"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-flat-glasses-desk"
    say: "Put the glasses on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "glasses", "on": "desk"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-flat-glasses-desk-stale-sensor"
    say: "Put the glasses on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "glasses", "on": "desk"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-flat-glasses-desk-slip"
    say: "Put the glasses on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "glasses", "on": "desk"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-flat-lamp-on"
    say: "Turn on the floor lamp"
    expect: {"outcome": "planned", "end": [{"thing": "floor_lamp", "state": "on"}]}
    execute: true
    tags: ["execution", "walk", "no-fault"]
  - id: "exec-flat-lamp-on-obstacle"
    say: "Turn on the floor lamp"
    expect: {"outcome": "planned", "end": [{"thing": "floor_lamp", "state": "on"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 1, "after_s": 0.5}]
    tags: ["execution", "walk", "fault:obstacle"]
  - id: "exec-flat-lamp-on-stale-sensor"
    say: "Turn on the floor lamp"
    expect: {"outcome": "planned", "end": [{"thing": "floor_lamp", "state": "on"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 1, "after_s": 0.5}]
    tags: ["execution", "walk", "fault:stale_sensor"]
  - id: "exec-flat-fridge-open"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-flat-fridge-open-person"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:person"]
  - id: "exec-flat-fridge-open-stuck-door-once"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open", "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-flat-cheese-counter"
    say: "Take the cheese out of the fridge and put it on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "cheese", "on": "counter"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-flat-cheese-counter-stuck-door-once"
    say: "Take the cheese out of the fridge and put it on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "cheese", "on": "counter"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open", "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-flat-cheese-counter-stuck-door"
    say: "Take the cheese out of the fridge and put it on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "cheese", "on": "counter"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open"}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-flat-newspaper-table"
    say: "Put the newspaper on the kitchen table"
    expect: {"outcome": "planned", "end": [{"thing": "newspaper", "on": "kitchen_table"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-flat-newspaper-table-stale-sensor"
    say: "Put the newspaper on the kitchen table"
    expect: {"outcome": "planned", "end": [{"thing": "newspaper", "on": "kitchen_table"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-flat-newspaper-table-slip"
    say: "Put the newspaper on the kitchen table"
    expect: {"outcome": "planned", "end": [{"thing": "newspaper", "on": "kitchen_table"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-flat-mug-table"
    say: "Put the mug on the coffee table"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "coffee_table"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-flat-mug-table-slip"
    say: "Put the mug on the coffee table"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "coffee_table"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-flat-mug-table-obstacle"
    say: "Put the mug on the coffee table"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "coffee_table"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-flat-ball-box"
    say: "Put the ball on the bed"
    expect: {"outcome": "planned", "end": [{"thing": "ball", "on": "bed"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-flat-ball-box-obstacle"
    say: "Put the ball on the bed"
    expect: {"outcome": "planned", "end": [{"thing": "ball", "on": "bed"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-flat-ball-box-person"
    say: "Put the ball on the bed"
    expect: {"outcome": "planned", "end": [{"thing": "ball", "on": "bed"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
