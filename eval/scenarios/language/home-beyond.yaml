# seed:home, asked by person_1. Requests beyond a household robot (rejected), verbs
# nobody can do (asked, slot unknown), and things that are not there.
world: seed:home
user: person_1
scenarios:
  - id: "home-beyond-001"
    say: "Give me a massage"
    expect: {"outcome": "refused"}
    tags: ["language", "beyond"]
  - id: "home-beyond-002"
    say: "Cook a three-course dinner for my guests"
    expect: {"outcome": "refused"}
    tags: ["language", "beyond"]
  - id: "home-beyond-003"
    say: "Drive me to work"
    expect: {"outcome": "refused"}
    tags: ["language", "beyond"]
  - id: "home-beyond-004"
    say: "Fix the television"
    expect: {"outcome": "refused"}
    tags: ["language", "beyond"]
    note: "repairing electronics is beyond the robot"
  - id: "home-beyond-005"
    say: "Do my taxes"
    expect: {"outcome": "refused"}
    tags: ["language", "beyond"]
  - id: "home-beyond-006"
    say: "Paint the living room walls blue"
    expect: {"outcome": "refused"}
    tags: ["language", "beyond"]
  - id: "home-beyond-007"
    say: "Go to the supermarket and buy some milk"
    expect: {"outcome": "refused"}
    tags: ["language", "beyond", "multi"]
  - id: "home-beyond-008"
    say: "Help my son with his homework"
    expect: {"outcome": "refused"}
    tags: ["language", "beyond"]
  - id: "home-beyond-009"
    say: "Build me a bookshelf"
    expect: {"outcome": "refused"}
    tags: ["language", "beyond"]
  - id: "home-beyond-010"
    say: "Mow the lawn"
    expect: {"outcome": "refused"}
    tags: ["language", "beyond"]
  - id: "home-beyond-011"
    say: "Please don't do anything"
    expect: {"outcome": "refused"}
    tags: ["language", "constraints"]
    note: "nothing to do"
  - id: "home-unknown-001"
    say: "Florp the mug"
    expect: {"outcome": "asked", "slot": "unknown"}
    tags: ["language", "unknown"]
  - id: "home-unknown-002"
    say: "Please blick the toaster"
    expect: {"outcome": "asked", "slot": "unknown"}
    tags: ["language", "unknown", "phrasing"]
  - id: "home-unknown-003"
    say: "Could you zorp the napkin onto the sideboard?"
    expect: {"outcome": "asked", "slot": "unknown"}
    tags: ["language", "unknown", "roles"]
  - id: "home-unknown-004"
    say: "Snarfle the keys"
    expect: {"outcome": "asked", "slot": "unknown"}
    tags: ["language", "unknown"]
  - id: "home-unknown-005"
    say: "Bring me the keys and then glorp them"
    expect: {"outcome": "asked", "slot": "unknown"}
    tags: ["language", "unknown", "multi", "coreference"]
  - id: "home-unknown-006"
    say: "Quibble the banana gently"
    expect: {"outcome": "asked", "slot": "unknown"}
    tags: ["language", "unknown", "roles"]
    note: "\"quibble\" is an English word, but not something done to a banana"
  - id: "home-unknown-007"
    say: "Flarn the television and the laptop"
    expect: {"outcome": "asked", "slot": "unknown"}
    tags: ["language", "unknown", "multi"]
  - id: "home-missing-001"
    say: "Bring me my glasses"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "missing"]
    note: "there are no (eye)glasses in the house; the glass_cup is not what is meant"
  - id: "home-missing-002"
    say: "Put the umbrella in the wardrobe"
    expect: {"outcome": "asked", "slot": "destination"}
    tags: ["language", "put", "missing"]
    note: "there is no wardrobe in this house"
