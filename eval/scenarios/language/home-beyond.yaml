# seed:home, asked by person_1. Requests beyond a household robot (rejected), verbs
# nobody can do (asked, slot unknown), and things that are not there.
world: seed:home
user: person_1
cases:
  - id: home-beyond-001
    say: "Give me a massage"
    expect: rejected
    tags: [beyond]
  - id: home-beyond-002
    say: "Cook a three-course dinner for my guests"
    expect: rejected
    tags: [beyond]
  - id: home-beyond-003
    say: "Drive me to work"
    expect: rejected
    tags: [beyond]
  - id: home-beyond-004
    say: "Fix the television"
    expect: rejected
    tags: [beyond]
    note: repairing electronics is beyond the robot
  - id: home-beyond-005
    say: "Do my taxes"
    expect: rejected
    tags: [beyond]
  - id: home-beyond-006
    say: "Paint the living room walls blue"
    expect: rejected
    tags: [beyond]
  - id: home-beyond-007
    say: "Go to the supermarket and buy some milk"
    expect: rejected
    tags: [beyond, multi]
  - id: home-beyond-008
    say: "Help my son with his homework"
    expect: rejected
    tags: [beyond]
  - id: home-beyond-009
    say: "Build me a bookshelf"
    expect: rejected
    tags: [beyond]
  - id: home-beyond-010
    say: "Mow the lawn"
    expect: rejected
    tags: [beyond]
  - id: home-beyond-011
    say: "Please don't do anything"
    expect: rejected
    tags: [constraints]
    note: nothing to do
  - id: home-unknown-001
    say: "Florp the mug"
    expect: asked
    slot: unknown
    tags: [unknown]
  - id: home-unknown-002
    say: "Please blick the toaster"
    expect: asked
    slot: unknown
    tags: [unknown, phrasing]
  - id: home-unknown-003
    say: "Could you zorp the napkin onto the sideboard?"
    expect: asked
    slot: unknown
    tags: [unknown, roles]
  - id: home-unknown-004
    say: "Snarfle the keys"
    expect: asked
    slot: unknown
    tags: [unknown]
  - id: home-unknown-005
    say: "Bring me the keys and then glorp them"
    expect: asked
    slot: unknown
    tags: [unknown, multi, coreference]
  - id: home-unknown-006
    say: "Quibble the banana gently"
    expect: asked
    slot: unknown
    tags: [unknown, roles]
    note: '"quibble" is an English word, but not something done to a banana'
  - id: home-unknown-007
    say: "Flarn the television and the laptop"
    expect: asked
    slot: unknown
    tags: [unknown, multi]
  - id: home-missing-001
    say: "Bring me my glasses"
    expect: asked
    slot: object
    tags: [fetch, missing]
    note: there are no (eye)glasses in the house; the glass_cup is not what is meant
  - id: home-missing-002
    say: "Put the umbrella in the wardrobe"
    expect: asked
    slot: destination
    tags: [put, missing]
    note: there is no wardrobe in this house
