# office (inventory), asked by sam. Drinks: coffee (on the desk), water (on the
# counter), milk (fridge). Books: book (desk), book_2 (bookshelf). Food: sandwich,
# yogurt. Cups: mug, paper_cup. Tables: desk, counter. Sockets: power_outlet,
# power_strip.
world: office
user: sam
cases:
  - id: office-amb-001
    say: "Bring me a drink"
    expect: asked
    slot: object
    tags: [fetch, ambiguous]
    twin: office-amb-002
  - id: office-amb-002
    say: "Bring me the water"
    expect: planned
    steps: ["grab(water)"]
    tags: [fetch, clear]
    twin: office-amb-001
  - id: office-amb-003
    say: "Bring me a book"
    expect: asked
    slot: object
    tags: [fetch, ambiguous]
    twin: office-amb-004
  - id: office-amb-004
    say: "Bring me the book from the bookshelf"
    expect: planned
    steps: ["grab(book_2)"]
    tags: [fetch, clear, roles]
    twin: office-amb-003
    note: the book on the bookshelf is book_2
  - id: office-amb-005
    say: "Bring me something to eat"
    expect: asked
    slot: object
    tags: [fetch, ambiguous]
    twin: office-amb-006
  - id: office-amb-006
    say: "Bring me the yogurt"
    expect: planned
    steps: ["grab(yogurt)"]
    tags: [fetch, clear]
    twin: office-amb-005
  - id: office-amb-007
    say: "Get me a cup"
    expect: asked
    slot: object
    tags: [fetch, ambiguous]
    twin: office-amb-008
  - id: office-amb-008
    say: "Get me the paper cup"
    expect: planned
    steps: ["grab(paper_cup)"]
    tags: [fetch, clear]
    twin: office-amb-007
  - id: office-amb-009
    say: "Put the yogurt on the table"
    expect: asked
    slot: destination
    tags: [put, ambiguous]
    twin: office-amb-010
  - id: office-amb-010
    say: "Put the yogurt on the desk"
    expect: planned
    steps: ["put_on(yogurt, desk)"]
    tags: [put, clear]
    twin: office-amb-009
  - id: office-amb-011
    say: "Plug it in"
    expect: asked
    slot: object
    tags: [plug, ambiguous, coreference]
    twin: office-amb-012
  - id: office-amb-012
    say: "Plug the printer into the power outlet"
    expect: planned
    steps: ["plug_in(printer, power_outlet)"]
    tags: [plug, clear, roles]
    twin: office-amb-011
  - id: office-amb-013
    say: "Bring me the phone"
    expect: planned
    steps: ["grab(phone)"]
    tags: [fetch, clear]
    note: one phone
  - id: office-amb-014
    say: "Bring me the projector"
    expect: asked
    slot: object
    tags: [fetch, missing]
    note: there is no projector in this office
  - id: office-amb-015
    say: "Turn on the fan"
    expect: asked
    slot: object
    tags: [switch, missing]
    note: there is no fan
  - id: office-dlg-001
    say: "Bring me a drink"
    answers: ["anything but coffee"]
    expect: planned
    tags: [fetch, dialogue, constraints]
    note: the water or the milk; no step is fixed
  - id: office-dlg-002
    say: "Bring me a book"
    answers: ["the one on the desk"]
    expect: planned
    steps: ["grab(book)"]
    tags: [fetch, dialogue, roles]
  - id: office-dlg-003
    say: "Bring me something to eat"
    answers: ["2"]
    expect: planned
    steps: ["grab(yogurt)"]
    tags: [fetch, dialogue]
    note: a pick by number; assumes name order (sandwich, yogurt)
  - id: office-dlg-004
    say: "Get me a cup"
    answers: ["the paper one"]
    expect: planned
    steps: ["grab(paper_cup)"]
    tags: [fetch, dialogue]
  - id: office-dlg-005
    say: "Put the yogurt on the table"
    answers: ["the counter in the kitchenette"]
    expect: planned
    steps: ["put_on(yogurt, counter)"]
    tags: [put, dialogue, roles]
  - id: office-dlg-006
    say: "Bring me a drink"
    answers: ["the coffee, and make it hot"]
    expect: planned
    steps: ["grab(coffee)"]
    tags: [fetch, dialogue]
