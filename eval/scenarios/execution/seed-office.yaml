# seed:office, asked by employee_1: everyday tasks executed in the simulation, each once
# without a fault and once with each of two faults that fit it (a held thing
# can slip, a door can stick, anyone can step into the way).
world: seed:office
user: employee_1
scenarios:
  - id: "exec-seed-office-mug-desk"
    say: "Put the mug_1 on desk 2"
    expect: {"outcome": "planned", "end": [{"thing": "mug_1", "on": "desk_2"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-office-mug-desk-slip"
    say: "Put the mug_1 on desk 2"
    expect: {"outcome": "planned", "end": [{"thing": "mug_1", "on": "desk_2"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-seed-office-mug-desk-obstacle"
    say: "Put the mug_1 on desk 2"
    expect: {"outcome": "planned", "end": [{"thing": "mug_1", "on": "desk_2"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-office-notes-desk"
    say: "Take the meeting notes to the manager desk"
    expect: {"outcome": "planned", "end": [{"thing": "meeting_notes", "on": "manager_desk"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-office-notes-desk-obstacle"
    say: "Take the meeting notes to the manager desk"
    expect: {"outcome": "planned", "end": [{"thing": "meeting_notes", "on": "manager_desk"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-office-notes-desk-person"
    say: "Take the meeting notes to the manager desk"
    expect: {"outcome": "planned", "end": [{"thing": "meeting_notes", "on": "manager_desk"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-office-printout-desk"
    say: "Put the printout on desk 1"
    expect: {"outcome": "planned", "end": [{"thing": "printout", "on": "desk_1"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-office-printout-desk-person"
    say: "Put the printout on desk 1"
    expect: {"outcome": "planned", "end": [{"thing": "printout", "on": "desk_1"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-office-printout-desk-stale-sensor"
    say: "Put the printout on desk 1"
    expect: {"outcome": "planned", "end": [{"thing": "printout", "on": "desk_1"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-office-lamp-on"
    say: "Turn on the desk lamp"
    expect: {"outcome": "planned", "end": [{"thing": "desk_lamp", "state": "on"}]}
    execute: true
    tags: ["execution", "walk", "no-fault"]
  - id: "exec-seed-office-lamp-on-person"
    say: "Turn on the desk lamp"
    expect: {"outcome": "planned", "end": [{"thing": "desk_lamp", "state": "on"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "walk", "fault:person"]
  - id: "exec-seed-office-lamp-on-obstacle"
    say: "Turn on the desk lamp"
    expect: {"outcome": "planned", "end": [{"thing": "desk_lamp", "state": "on"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 1, "after_s": 0.5}]
    tags: ["execution", "walk", "fault:obstacle"]
  - id: "exec-seed-office-fridge-open"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-seed-office-fridge-open-stuck-door"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open"}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-seed-office-fridge-open-person"
    say: "Open the fridge"
    expect: {"outcome": "planned", "end": [{"thing": "fridge", "state": "open"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:person"]
  - id: "exec-seed-office-milk-counter"
    say: "Take the milk out of the fridge and put it on the kitchenette counter"
    expect: {"outcome": "planned", "end": [{"thing": "milk", "on": "kitchenette_counter"}]}
    execute: true
    tags: ["execution", "door", "no-fault"]
  - id: "exec-seed-office-milk-counter-person"
    say: "Take the milk out of the fridge and put it on the kitchenette counter"
    expect: {"outcome": "planned", "end": [{"thing": "milk", "on": "kitchenette_counter"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:person"]
  - id: "exec-seed-office-milk-counter-stuck-door-once"
    say: "Take the milk out of the fridge and put it on the kitchenette counter"
    expect: {"outcome": "planned", "end": [{"thing": "milk", "on": "kitchenette_counter"}]}
    execute: true
    faults: [{"kind": "stuck_door", "during": "open", "lasts_s": 2.0}]
    tags: ["execution", "door", "fault:stuck_door"]
  - id: "exec-seed-office-photo-shelf"
    say: "Put the framed photo on the bookshelf"
    expect: {"outcome": "planned", "end": [{"thing": "framed_photo", "on": "bookshelf"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-office-photo-shelf-person"
    say: "Put the framed photo on the bookshelf"
    expect: {"outcome": "planned", "end": [{"thing": "framed_photo", "on": "bookshelf"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
  - id: "exec-seed-office-photo-shelf-stale-sensor"
    say: "Put the framed photo on the bookshelf"
    expect: {"outcome": "planned", "end": [{"thing": "framed_photo", "on": "bookshelf"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-office-glass-counter"
    say: "Put the drinking glass on the kitchenette shelf"
    expect: {"outcome": "planned", "end": [{"thing": "drinking_glass", "on": "kitchenette_shelf"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-office-glass-counter-stale-sensor"
    say: "Put the drinking glass on the kitchenette shelf"
    expect: {"outcome": "planned", "end": [{"thing": "drinking_glass", "on": "kitchenette_shelf"}]}
    execute: true
    faults: [{"kind": "stale_sensor", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:stale_sensor"]
  - id: "exec-seed-office-glass-counter-slip"
    say: "Put the drinking glass on the kitchenette shelf"
    expect: {"outcome": "planned", "end": [{"thing": "drinking_glass", "on": "kitchenette_shelf"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-seed-office-brochures-desk"
    say: "Put the brochures on the reception desk"
    expect: {"outcome": "planned", "end": [{"thing": "brochures", "on": "reception_desk"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-office-brochures-desk-slip"
    say: "Put the brochures on the reception desk"
    expect: {"outcome": "planned", "end": [{"thing": "brochures", "on": "reception_desk"}]}
    execute: true
    faults: [{"kind": "slip", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:slip"]
  - id: "exec-seed-office-brochures-desk-obstacle"
    say: "Put the brochures on the reception desk"
    expect: {"outcome": "planned", "end": [{"thing": "brochures", "on": "reception_desk"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-office-headphones-desk"
    say: "Put the headphones on desk 3"
    expect: {"outcome": "planned", "end": [{"thing": "headphones", "on": "desk_3"}]}
    execute: true
    tags: ["execution", "carry", "no-fault"]
  - id: "exec-seed-office-headphones-desk-obstacle"
    say: "Put the headphones on desk 3"
    expect: {"outcome": "planned", "end": [{"thing": "headphones", "on": "desk_3"}]}
    execute: true
    faults: [{"kind": "obstacle", "during": "walk_to", "nth": 2, "after_s": 1.0}]
    tags: ["execution", "carry", "fault:obstacle"]
  - id: "exec-seed-office-headphones-desk-person"
    say: "Put the headphones on desk 3"
    expect: {"outcome": "planned", "end": [{"thing": "headphones", "on": "desk_3"}]}
    execute: true
    faults: [{"kind": "person", "during": "walk_to", "nth": 1, "after_s": 0.5, "lasts_s": 2.0}]
    tags: ["execution", "carry", "fault:person"]
