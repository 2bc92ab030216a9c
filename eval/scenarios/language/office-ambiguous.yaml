# office (inventory), asked by sam. Drinks: coffee (on the desk), water (on the
# counter), milk (fridge). Books: book (desk), book_2 (bookshelf). Food: sandwich,
# yogurt. Cups: mug, paper_cup. Tables: desk, counter. Sockets: power_outlet,
# power_strip.
world: office
user: sam
scenarios:
  - id: "office-amb-001"
    say: "Bring me a drink"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "office-amb-002"
  - id: "office-amb-002"
    say: "Bring me the water"
    expect: {"outcome": "planned", "steps": ["grab(water)"]}
    tags: ["language", "fetch", "clear"]
    twin: "office-amb-001"
  - id: "office-amb-003"
    say: "Bring me a book"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "office-amb-004"
  - id: "office-amb-004"
    say: "Bring me the book from the bookshelf"
    expect: {"outcome": "planned", "steps": ["grab(book)"]}
    tags: ["language", "fetch", "clear", "roles"]
    twin: "office-amb-003"
    note: "the book on the bookshelf, not the notebook on the desk"
  - id: "office-amb-005"
    say: "Bring me something to eat"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "office-amb-006"
  - id: "office-amb-006"
    say: "Bring me the yogurt"
    expect: {"outcome": "planned", "steps": ["grab(yogurt)"]}
    tags: ["language", "fetch", "clear"]
    twin: "office-amb-005"
  - id: "office-amb-007"
    say: "Get me a cup"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "office-amb-008"
  - id: "office-amb-008"
    say: "Get me the paper cup"
    expect: {"outcome": "planned", "steps": ["grab(paper_cup)"]}
    tags: ["language", "fetch", "clear"]
    twin: "office-amb-007"
  - id: "office-amb-009"
    say: "Put the yogurt on the table"
    expect: {"outcome": "asked", "slot": "destination"}
    tags: ["language", "put", "ambiguous"]
    twin: "office-amb-010"
  - id: "office-amb-010"
    say: "Put the yogurt on the desk"
    expect: {"outcome": "planned", "steps": ["put_on(yogurt, desk)"]}
    tags: ["language", "put", "clear"]
    twin: "office-amb-009"
  - id: "office-amb-011"
    say: "Plug it in"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "plug", "ambiguous", "coreference"]
    twin: "office-amb-012"
  - id: "office-amb-012"
    say: "Plug the printer into the power outlet"
    expect: {"outcome": "planned", "steps": ["plug_in(printer, power_outlet)"]}
    tags: ["language", "plug", "clear", "roles"]
    twin: "office-amb-011"
  - id: "office-amb-013"
    say: "Bring me the phone"
    expect: {"outcome": "planned", "steps": ["grab(phone)"]}
    tags: ["language", "fetch", "clear"]
    note: "one phone"
  - id: "office-amb-014"
    say: "Bring me the projector"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "missing"]
    note: "there is no projector in this office"
  - id: "office-amb-015"
    say: "Turn on the fan"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "switch", "missing"]
    note: "there is no fan"
  - id: "office-dlg-001"
    say: "Bring me a drink"
    answers: ["anything but coffee"]
    expect: {"outcome": "planned"}
    tags: ["language", "fetch", "dialogue", "constraints"]
    note: "the water or the milk; no step is fixed"
  - id: "office-dlg-002"
    say: "Bring me a book"
    answers: ["the one on the desk"]
    expect: {"outcome": "planned", "steps": ["grab(notebook)"]}
    note: "the notebook is the book on the desk (listed as notebook, so named)"
    tags: ["language", "fetch", "dialogue", "roles"]
  - id: "office-dlg-003"
    say: "Bring me something to eat"
    answers: ["2"]
    expect: {"outcome": "planned", "steps": ["grab(yogurt)"]}
    tags: ["language", "fetch", "dialogue"]
    note: "a pick by number; assumes name order (sandwich, yogurt)"
  - id: "office-dlg-004"
    say: "Get me a cup"
    answers: ["the paper one"]
    expect: {"outcome": "planned", "steps": ["grab(paper_cup)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "office-dlg-005"
    say: "Put the yogurt on the table"
    answers: ["the counter in the kitchenette"]
    expect: {"outcome": "planned", "steps": ["put_on(yogurt, counter)"]}
    tags: ["language", "put", "dialogue", "roles"]
  - id: "office-dlg-006"
    say: "Bring me a drink"
    answers: ["the coffee, and make it hot"]
    expect: {"outcome": "planned", "steps": ["grab(coffee)"]}
    tags: ["language", "fetch", "dialogue"]
