# flat (inventory), asked by alex (a resident, in the living room). Kitchen work:
# heat / toast / boil, cut, pour, fill, empty, break, stir, spread, wash, wipe,
# throw away, light / blow out, stove and dishwasher. The bowl is inside the
# microwave; the glass, mug, plate, fork, spoon are in the kitchen cabinet.
world: flat
user: alex
scenarios:
  - id: "flat-kitchen-001"
    say: "Toast the bread"
    expect: {"outcome": "planned", "steps": ["put_in(bread, toaster)", "turn_on(toaster)"]}
    tags: ["language", "heat", "single"]
  - id: "flat-kitchen-002"
    say: "Make me some toast"
    expect: {"outcome": "planned", "steps": ["put_in(bread, toaster)", "turn_on(toaster)"]}
    tags: ["language", "heat", "single", "phrasing"]
  - id: "flat-kitchen-003"
    say: "Boil the kettle"
    expect: {"outcome": "planned", "steps": ["turn_on(kettle)"]}
    tags: ["language", "heat", "switch", "single"]
  - id: "flat-kitchen-004"
    say: "Boil some water in the kettle"
    expect: {"outcome": "planned", "steps": ["turn_on(kettle)"]}
    tags: ["language", "heat", "single", "roles"]
  - id: "flat-kitchen-005"
    say: "Fill the kettle at the tap and switch it on"
    expect: {"outcome": "planned", "steps": ["fill(kettle, faucet)", "turn_on(kettle)"]}
    tags: ["language", "fill", "switch", "multi", "coreference"]
  - id: "flat-kitchen-006"
    say: "Warm up the milk in the microwave"
    expect: {"outcome": "planned", "steps": ["grab(milk)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "roles"]
    note: "corrected - the milk is in a cardboard carton, so it is poured into something first (which container is open) and that is heated; the carton itself does not go in"
  - id: "flat-kitchen-007"
    say: "Heat the coffee in the microwave for thirty seconds"
    expect: {"outcome": "planned", "steps": ["put_in(coffee, microwave)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "roles"]
  - id: "flat-kitchen-008"
    say: "Crack the egg into the frying pan"
    expect: {"outcome": "planned", "steps": ["grab(egg)", "break(egg, frying_pan)"]}
    tags: ["language", "break", "single", "roles"]
  - id: "flat-kitchen-009"
    say: "Break the egg into the bowl"
    expect: {"outcome": "planned", "steps": ["break(egg, bowl)"]}
    tags: ["language", "break", "single", "roles"]
  - id: "flat-kitchen-010"
    say: "Slice the cheese"
    expect: {"outcome": "planned", "steps": ["cut(cheese)"]}
    tags: ["language", "cut", "single"]
  - id: "flat-kitchen-011"
    say: "Chop the apple on the cutting board with the knife"
    expect: {"outcome": "planned", "steps": ["put_on(apple, cutting_board)", "grab(knife)", "cut(apple)"]}
    tags: ["language", "cut", "single", "roles"]
  - id: "flat-kitchen-012"
    say: "Cut the bread into slices"
    expect: {"outcome": "planned", "steps": ["cut(bread)"]}
    tags: ["language", "cut", "single", "phrasing"]
  - id: "flat-kitchen-013"
    say: "Dice the apple"
    expect: {"outcome": "planned", "steps": ["cut(apple)"]}
    tags: ["language", "cut", "single", "phrasing"]
  - id: "flat-kitchen-014"
    say: "Peel the banana for me"
    expect: {"outcome": "planned", "steps": ["cut(banana)"]}
    tags: ["language", "cut", "single", "phrasing"]
    note: "there is no peel primitive; peeling is done with cut"
  - id: "flat-kitchen-015"
    say: "Pour the orange juice into the glass"
    expect: {"outcome": "planned", "steps": ["pour_into(orange_juice, glass)"]}
    tags: ["language", "pour", "single", "roles"]
  - id: "flat-kitchen-016"
    say: "Pour me some milk in a mug"
    expect: {"outcome": "planned", "steps": ["pour_into(milk, mug)"]}
    tags: ["language", "pour", "single", "phrasing"]
  - id: "flat-kitchen-017"
    say: "Pour the cooking oil into the frying pan"
    expect: {"outcome": "planned", "steps": ["pour_into(cooking_oil, frying_pan)"]}
    tags: ["language", "pour", "single"]
  - id: "flat-kitchen-018"
    say: "Fill the glass with water from the faucet"
    expect: {"outcome": "planned", "steps": ["fill(glass, faucet)"]}
    tags: ["language", "fill", "single", "roles"]
  - id: "flat-kitchen-019"
    say: "Fill up the bucket at the tap"
    expect: {"outcome": "planned", "steps": ["grab(bucket)", "fill(bucket, faucet)"]}
    tags: ["language", "fill", "single", "phrasing"]
  - id: "flat-kitchen-020"
    say: "Empty the wine glass into the sink"
    expect: {"outcome": "planned", "steps": ["grab(wine_glass)", "empty(wine_glass, sink)"]}
    tags: ["language", "empty", "single", "roles"]
  - id: "flat-kitchen-021"
    say: "Pour the pet food into the pet bowl"
    expect: {"outcome": "planned", "steps": ["pour_into(pet_food, pet_bowl)"]}
    tags: ["language", "pour", "single"]
  - id: "flat-kitchen-022"
    say: "Wash the frying pan"
    expect: {"outcome": "planned", "steps": ["wash(frying_pan)"]}
    tags: ["language", "wash", "single"]
  - id: "flat-kitchen-023"
    say: "Rinse the apple in the sink"
    expect: {"outcome": "planned", "steps": ["wash(apple)"]}
    tags: ["language", "wash", "single", "roles"]
  - id: "flat-kitchen-024"
    say: "Wash the plate and the fork"
    expect: {"outcome": "planned", "steps": ["wash(plate)", "wash(fork)"]}
    tags: ["language", "wash", "multi"]
  - id: "flat-kitchen-025"
    say: "Wipe down the kitchen table"
    expect: {"outcome": "planned", "steps": ["wipe(kitchen_table)"]}
    tags: ["language", "wipe", "single", "phrasing"]
  - id: "flat-kitchen-026"
    say: "Clean the counter with the paper towel"
    expect: {"outcome": "planned", "steps": ["grab(paper_towel)", "wipe(counter)"]}
    tags: ["language", "wipe", "single", "roles"]
  - id: "flat-kitchen-027"
    say: "Throw the napkin in the trash can"
    expect: {"outcome": "planned", "steps": ["throw(napkin, trash_bin)"]}
    tags: ["language", "throw", "single", "roles"]
  - id: "flat-kitchen-028"
    say: "Throw away the paper towel"
    expect: {"outcome": "planned", "steps": ["throw(paper_towel, trash_bin)"]}
    tags: ["language", "throw", "single"]
  - id: "flat-kitchen-029"
    say: "Put the newspaper in the recycling bin"
    expect: {"outcome": "planned", "steps": ["put_in(newspaper, recycling_bin)"]}
    tags: ["language", "put", "throw", "single"]
  - id: "flat-kitchen-030"
    say: "Stir the tea with the spoon"
    expect: {"outcome": "planned", "steps": ["stir(tea, spoon)"]}
    tags: ["language", "stir", "single", "roles"]
  - id: "flat-kitchen-031"
    say: "Mix the yogurt"
    expect: {"outcome": "planned", "steps": ["stir(yogurt, spoon)"]}
    note: "no tool said: the spoon there"
    tags: ["language", "stir", "single", "phrasing"]
  - id: "flat-kitchen-032"
    say: "Spread the cheese on the bread"
    expect: {"outcome": "planned", "steps": ["spread(cheese, bread)"]}
    tags: ["language", "spread", "single", "roles"]
  - id: "flat-kitchen-033"
    say: "Light the candle"
    expect: {"outcome": "planned", "steps": ["light(candle)"]}
    tags: ["language", "light", "single"]
  - id: "flat-kitchen-034"
    say: "Blow out the candle"
    expect: {"outcome": "planned", "steps": ["extinguish(candle)"]}
    tags: ["language", "light", "single"]
  - id: "flat-kitchen-035"
    say: "Light the candle with the matches"
    expect: {"outcome": "planned", "steps": ["grab(matches)", "light(candle)"]}
    tags: ["language", "light", "single", "roles"]
  - id: "flat-kitchen-036"
    say: "Light the fireplace"
    expect: {"outcome": "planned", "steps": ["light(fireplace)"]}
    tags: ["language", "light", "single"]
  - id: "flat-kitchen-037"
    say: "Put out the fire in the fireplace"
    expect: {"outcome": "planned", "steps": ["extinguish(fireplace)"]}
    tags: ["language", "light", "single", "phrasing"]
  - id: "flat-kitchen-038"
    say: "Turn on the stove"
    expect: {"outcome": "planned", "steps": ["turn_on(stove)"]}
    tags: ["language", "switch", "single"]
  - id: "flat-kitchen-039"
    say: "Switch off the hob"
    expect: {"outcome": "planned", "steps": ["turn_off(stove)"]}
    tags: ["language", "switch", "single", "phrasing"]
    note: "synonym"
  - id: "flat-kitchen-040"
    say: "Load the plate into the dishwasher"
    expect: {"outcome": "planned", "steps": ["put_in(plate, dishwasher)"]}
    tags: ["language", "put", "single", "phrasing"]
  - id: "flat-kitchen-041"
    say: "Turn on the dishwasher"
    expect: {"outcome": "planned", "steps": ["turn_on(dishwasher)"]}
    tags: ["language", "switch", "single"]
  - id: "flat-kitchen-042"
    say: "Snuff out the candle, please"
    expect: {"outcome": "planned", "steps": ["extinguish(candle)"]}
    tags: ["language", "light", "single", "phrasing"]
  - id: "flat-kitchen-043"
    say: "microwave the milk"
    expect: {"outcome": "planned", "steps": ["grab(milk)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "phrasing"]
    note: "corrected - the milk is in a cardboard carton, so it is poured into something first (which container is open) and that is heated; the carton itself does not go in"
  - id: "flat-kitchen-044"
    say: "Fill the pot with water at the kitchen tap"
    expect: {"outcome": "planned", "steps": ["fill(pot, faucet)"]}
    tags: ["language", "fill", "single", "roles"]
