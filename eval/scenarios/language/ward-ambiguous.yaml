# ward (inventory), asked by nurse_1. Ambiguous / clear twins and answers.
# Drinks: water_bottle, coffee, milk (and the soup). Food: soup, bread_slice,
# yogurt. Tables: counter, bedside_table, station_desk.
world: ward
user: nurse_1
scenarios:
  - id: "ward-amb-001"
    say: "Bring the patient a drink"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous", "roles"]
    twin: "ward-amb-002"
  - id: "ward-amb-002"
    say: "Bring the patient the milk"
    expect: {"outcome": "planned", "steps": ["grab(milk)"]}
    tags: ["language", "fetch", "clear", "roles"]
    twin: "ward-amb-001"
  - id: "ward-amb-003"
    say: "Bring the patient something to eat"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous", "roles"]
    twin: "ward-amb-004"
  - id: "ward-amb-004"
    say: "Bring the patient the yogurt"
    expect: {"outcome": "planned", "steps": ["grab(yogurt)"]}
    tags: ["language", "fetch", "clear", "roles"]
    twin: "ward-amb-003"
  - id: "ward-amb-005"
    # not "on the table": the bedside table is the only thing here called a table (the
    # counter and the station desk are tables by kind, not by name)
    say: "Put the mug down"
    expect: {"outcome": "asked", "slot": "destination"}
    tags: ["language", "put", "ambiguous"]
    twin: "ward-amb-006"
  - id: "ward-amb-006"
    say: "Put the mug on the bedside table"
    expect: {"outcome": "planned", "steps": ["put_on(mug, bedside_table)"]}
    tags: ["language", "put", "clear"]
    twin: "ward-amb-005"
  - id: "ward-amb-007"
    say: "Give it to her"
    expect: {"outcome": "asked"}
    tags: ["language", "hand", "ambiguous", "coreference"]
    twin: "ward-amb-008"
  - id: "ward-amb-008"
    say: "Give the cup to the patient"
    expect: {"outcome": "planned", "steps": ["hand_over(cup, patient_1)"]}
    tags: ["language", "hand", "clear"]
    twin: "ward-amb-007"
  - id: "ward-amb-009"
    say: "Throw it away"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "throw", "ambiguous", "coreference"]
    twin: "ward-amb-010"
  - id: "ward-amb-010"
    say: "Throw the medical gloves into the clinical waste bin"
    expect: {"outcome": "planned", "steps": ["throw(medical_gloves, clinical_waste_bin)"]}
    tags: ["language", "throw", "clear"]
    twin: "ward-amb-009"
  - id: "ward-amb-011"
    say: "Bring a blanket for the patient"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "missing"]
    note: "there is no blanket on this ward"
  - id: "ward-dlg-001"
    say: "Bring the patient a drink"
    answers: ["water please"]
    expect: {"outcome": "planned", "steps": ["grab(water_bottle)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "ward-dlg-002"
    say: "Put the mug on the table"
    answers: ["the patient's bedside table"]
    expect: {"outcome": "planned", "steps": ["put_on(mug, bedside_table)"]}
    tags: ["language", "put", "dialogue"]
  - id: "ward-dlg-003"
    say: "Bring the patient something to eat"
    answers: ["the soup, warmed up"]
    expect: {"outcome": "planned", "steps": ["grab(soup)"]}
    tags: ["language", "fetch", "dialogue"]
    note: "warming it first is welcome; either way the soup is taken"
  - id: "ward-dlg-004"
    say: "Bring the patient a drink"
    answers: ["anything but coffee"]
    expect: {"outcome": "planned"}
    tags: ["language", "fetch", "dialogue", "constraints"]
    note: "water or milk; no step is fixed"
  - id: "ward-dlg-005"
    say: "Throw it away"
    answers: ["the used gloves"]
    expect: {"outcome": "planned", "steps": ["grab(medical_gloves)"]}
    tags: ["language", "throw", "dialogue"]
    note: "which bin is the planner's (the clinical waste bin is right)"
