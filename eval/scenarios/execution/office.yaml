# office, asked by sam: everyday tasks executed in the simulation, each once
# without a fault and once with each of two faults that fit it (a held thing
# can slip, a door can stick, anyone can step into the way).
world: office
user: sam
scenarios:
  - id: "exec-office-mug-desk"
    say: "Put the mug on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "desk"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-office-mug-desk-slip"
    say: "Put the mug on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "desk"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-office-mug-desk-obstacle"
    say: "Put the mug on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "mug", "on": "desk"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-office-book-shelf"
    say: "Put the book on the bookshelf"
    expect: {"outcome": "planned", "end": [{"thing": "book", "on": "bookshelf"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-office-book-shelf-obstacle"
    say: "Put the book on the bookshelf"
    expect: {"outcome": "planned", "end": [{"thing": "book", "on": "bookshelf"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-office-book-shelf-person"
    say: "Put the book on the bookshelf"
    expect: {"outcome": "planned", "end": [{"thing": "book", "on": "bookshelf"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-office-stapler-counter"
    say: "Put the stapler on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "stapler", "on": "counter"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-office-stapler-counter-person"
    say: "Put the stapler on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "stapler", "on": "counter"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-office-stapler-counter-stale-sensor"
    say: "Put the stapler on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "stapler", "on": "counter"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-office-lamp-on"
    say: "Turn on the desk lamp"
    expect: {"outcome": "planned", "end": [{"thing": "desk_lamp", "state": "on"}]}
    execute: true
    tags: ["execution", "walk", "no-fault"]
  - id: "exec-office-lamp-on-person"
    say: "Turn on the desk lamp"
    expect: {"outcome": "planned", "end": [{"thing": "desk_lamp", "state": "on"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "walk", "fault:person"]
  - id: "exec-office-lamp-on-obstacle"
    say: "Turn on the desk lamp"
    expect: {"outcome": "planned", "end": [{"thing": "desk_lamp", "state": "on"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 1, "after_s": 0.5}]
    tags: ["execution", "walk", "fault:obstacle"]
  - id: "exec-office-fridge-open"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-office-fridge-open-stuck-door"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open"}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-office-fridge-open-person"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:person"]
  - id: "exec-office-yogurt-counter"
    say: "Take the yogurt out of the fridge and put it on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "yogurt", "on": "counter"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-office-yogurt-counter-person"
    say: "Take the yogurt out of the fridge and put it on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "yogurt", "on": "counter"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:person"]
  - id: "exec-office-yogurt-counter-stuck-door-once"
    say: "Take the yogurt out of the fridge and put it on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "yogurt", "on": "counter"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open", "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-office-cup-desk"
    say: "Put the paper cup on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "paper_cup", "on": "desk"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-office-cup-desk-person"
    say: "Put the paper cup on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "paper_cup", "on": "desk"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-office-cup-desk-stale-sensor"
    say: "Put the paper cup on the desk"
    expect: {"outcome": "planned", "end": [{"thing": "paper_cup", "on": "desk"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-office-passport-desk"
    say: "Put the passport on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "passport", "on": "counter"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-office-passport-desk-stale-sensor"
    say: "Put the passport on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "passport", "on": "counter"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-office-passport-desk-slip"
    say: "Put the passport on the counter"
    expect: {"outcome": "planned", "end": [{"thing": "passport", "on": "counter"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
