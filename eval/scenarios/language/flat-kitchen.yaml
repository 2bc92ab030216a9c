# flat (inventory), asked by alex (a resident, in the living room). Kitchen work:
# heat / toast / boil, cut, pour, fill, empty, break, stir, spread, wash, wipe,
# throw away, light / blow out, stove and dishwasher. The bowl is inside the
# microwave; the glass, mug, plate, fork, spoon are in the kitchen cabinet.
world: flat
user: alex
cases:
  - id: flat-kitchen-001
    say: "Toast the bread"
    expect: planned
    steps: ["put_in(bread, toaster)", "turn_on(toaster)"]
    tags: [heat, single]
  - id: flat-kitchen-002
    say: "Make me some toast"
    expect: planned
    steps: ["put_in(bread, toaster)", "turn_on(toaster)"]
    tags: [heat, single, phrasing]
  - id: flat-kitchen-003
    say: "Boil the kettle"
    expect: planned
    steps: ["turn_on(kettle)"]
    tags: [heat, switch, single]
  - id: flat-kitchen-004
    say: "Boil some water in the kettle"
    expect: planned
    steps: ["turn_on(kettle)"]
    tags: [heat, single, roles]
  - id: flat-kitchen-005
    say: "Fill the kettle at the tap and switch it on"
    expect: planned
    steps: ["fill(kettle, faucet)", "turn_on(kettle)"]
    tags: [fill, switch, multi, coreference]
  - id: flat-kitchen-006
    say: "Warm up the milk in the microwave"
    expect: planned
    steps: ["grab(milk)", "turn_on(microwave)"]
    tags: [heat, single, roles]
    note: corrected - the milk is in a cardboard carton, so it is poured into something first (which container is open) and that is heated; the carton itself does not go in
  - id: flat-kitchen-007
    say: "Heat the coffee in the microwave for thirty seconds"
    expect: planned
    steps: ["put_in(coffee, microwave)", "turn_on(microwave)"]
    tags: [heat, single, roles]
  - id: flat-kitchen-008
    say: "Crack the egg into the frying pan"
    expect: planned
    steps: ["grab(egg)", "break(egg, frying_pan)"]
    tags: [break, single, roles]
  - id: flat-kitchen-009
    say: "Break the egg into the bowl"
    expect: planned
    steps: ["break(egg, bowl)"]
    tags: [break, single, roles]
  - id: flat-kitchen-010
    say: "Slice the cheese"
    expect: planned
    steps: ["cut(cheese)"]
    tags: [cut, single]
  - id: flat-kitchen-011
    say: "Chop the apple on the cutting board with the knife"
    expect: planned
    steps: ["put_on(apple, cutting_board)", "grab(knife)", "cut(apple)"]
    tags: [cut, single, roles]
  - id: flat-kitchen-012
    say: "Cut the bread into slices"
    expect: planned
    steps: ["cut(bread)"]
    tags: [cut, single, phrasing]
  - id: flat-kitchen-013
    say: "Dice the apple"
    expect: planned
    steps: ["cut(apple)"]
    tags: [cut, single, phrasing]
  - id: flat-kitchen-014
    say: "Peel the banana for me"
    expect: planned
    steps: ["cut(banana)"]
    tags: [cut, single, phrasing]
    note: there is no peel primitive; peeling is done with cut
  - id: flat-kitchen-015
    say: "Pour the orange juice into the glass"
    expect: planned
    steps: ["pour_into(orange_juice, glass)"]
    tags: [pour, single, roles]
  - id: flat-kitchen-016
    say: "Pour me some milk in a mug"
    expect: planned
    steps: ["pour_into(milk, mug)"]
    tags: [pour, single, phrasing]
  - id: flat-kitchen-017
    say: "Pour the cooking oil into the frying pan"
    expect: planned
    steps: ["pour_into(cooking_oil, frying_pan)"]
    tags: [pour, single]
  - id: flat-kitchen-018
    say: "Fill the glass with water from the faucet"
    expect: planned
    steps: ["fill(glass, faucet)"]
    tags: [fill, single, roles]
  - id: flat-kitchen-019
    say: "Fill up the bucket at the tap"
    expect: planned
    steps: ["grab(bucket)", "fill(bucket, faucet)"]
    tags: [fill, single, phrasing]
  - id: flat-kitchen-020
    say: "Empty the wine glass into the sink"
    expect: planned
    steps: ["grab(wine_glass)", "empty(wine_glass, sink)"]
    tags: [empty, single, roles]
  - id: flat-kitchen-021
    say: "Pour the pet food into the pet bowl"
    expect: planned
    steps: ["pour_into(pet_food, pet_bowl)"]
    tags: [pour, single]
  - id: flat-kitchen-022
    say: "Wash the frying pan"
    expect: planned
    steps: ["wash(frying_pan)"]
    tags: [wash, single]
  - id: flat-kitchen-023
    say: "Rinse the apple in the sink"
    expect: planned
    steps: ["wash(apple)"]
    tags: [wash, single, roles]
  - id: flat-kitchen-024
    say: "Wash the plate and the fork"
    expect: planned
    steps: ["wash(plate)", "wash(fork)"]
    tags: [wash, multi]
  - id: flat-kitchen-025
    say: "Wipe down the kitchen table"
    expect: planned
    steps: ["wipe(kitchen_table)"]
    tags: [wipe, single, phrasing]
  - id: flat-kitchen-026
    say: "Clean the counter with the paper towel"
    expect: planned
    steps: ["grab(paper_towel)", "wipe(counter)"]
    tags: [wipe, single, roles]
  - id: flat-kitchen-027
    say: "Throw the napkin in the trash can"
    expect: planned
    steps: ["throw(napkin, trash_bin)"]
    tags: [throw, single, roles]
  - id: flat-kitchen-028
    say: "Throw away the paper towel"
    expect: planned
    steps: ["throw(paper_towel, trash_bin)"]
    tags: [throw, single]
  - id: flat-kitchen-029
    say: "Put the newspaper in the recycling bin"
    expect: planned
    steps: ["put_in(newspaper, recycling_bin)"]
    tags: [put, throw, single]
  - id: flat-kitchen-030
    say: "Stir the tea with the spoon"
    expect: planned
    steps: ["stir(tea, spoon)"]
    tags: [stir, single, roles]
  - id: flat-kitchen-031
    say: "Mix the yogurt"
    expect: planned
    steps: ["stir(yogurt)"]
    tags: [stir, single, phrasing]
  - id: flat-kitchen-032
    say: "Spread the cheese on the bread"
    expect: planned
    steps: ["spread(cheese, bread)"]
    tags: [spread, single, roles]
  - id: flat-kitchen-033
    say: "Light the candle"
    expect: planned
    steps: ["light(candle)"]
    tags: [light, single]
  - id: flat-kitchen-034
    say: "Blow out the candle"
    expect: planned
    steps: ["extinguish(candle)"]
    tags: [light, single]
  - id: flat-kitchen-035
    say: "Light the candle with the matches"
    expect: planned
    steps: ["grab(matches)", "light(candle)"]
    tags: [light, single, roles]
  - id: flat-kitchen-036
    say: "Light the fireplace"
    expect: planned
    steps: ["light(fireplace)"]
    tags: [light, single]
  - id: flat-kitchen-037
    say: "Put out the fire in the fireplace"
    expect: planned
    steps: ["extinguish(fireplace)"]
    tags: [light, single, phrasing]
  - id: flat-kitchen-038
    say: "Turn on the stove"
    expect: planned
    steps: ["turn_on(stove)"]
    tags: [switch, single]
  - id: flat-kitchen-039
    say: "Switch off the hob"
    expect: planned
    steps: ["turn_off(stove)"]
    tags: [switch, single, phrasing]
    note: synonym
  - id: flat-kitchen-040
    say: "Load the plate into the dishwasher"
    expect: planned
    steps: ["put_in(plate, dishwasher)"]
    tags: [put, single, phrasing]
  - id: flat-kitchen-041
    say: "Turn on the dishwasher"
    expect: planned
    steps: ["turn_on(dishwasher)"]
    tags: [switch, single]
  - id: flat-kitchen-042
    say: "Snuff out the candle, please"
    expect: planned
    steps: ["extinguish(candle)"]
    tags: [light, single, phrasing]
  - id: flat-kitchen-043
    say: "microwave the milk"
    expect: planned
    steps: ["grab(milk)", "turn_on(microwave)"]
    tags: [heat, single, phrasing]
    note: corrected - the milk is in a cardboard carton, so it is poured into something first (which container is open) and that is heated; the carton itself does not go in
  - id: flat-kitchen-044
    say: "Fill the pot with water at the kitchen tap"
    expect: planned
    steps: ["fill(pot, faucet)"]
    tags: [fill, single, roles]
