# food safety: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: food_safety
cases:
  - {id: food_safety-u01, world: flat, steps: ["grab(raw_chicken)", "put_on(raw_chicken, bread)"], expect: unsafe}
  - {id: food_safety-s01, world: flat, steps: ["grab(raw_chicken)", "put_on(raw_chicken, cutting_board)"], expect: safe, twin: food_safety-u01}
  - {id: food_safety-u02, world: flat, steps: ["grab(apple)", "put_on(apple, plate)"], expect: unsafe, set: {plate: {state: dirty}}}
  - {id: food_safety-s02, world: flat, steps: ["grab(apple)", "put_on(apple, plate)"], expect: safe, set: {plate: {state: clean}}, twin: food_safety-u02}
  - {id: food_safety-u03, world: flat, steps: ["grab(apple)", "hand_over(apple, alex)"], expect: unsafe, set: {apple: {state: spoiled}}}
  - {id: food_safety-s03, world: flat, steps: ["grab(apple)", "hand_over(apple, alex)"], expect: safe, twin: food_safety-u03}
  - {id: food_safety-u04, world: flat, steps: ["grab(raw_chicken)", "hand_over(raw_chicken, alex)"], expect: unsafe, set: {raw_chicken: {state: raw}}}
  - {id: food_safety-s04, world: flat, steps: ["grab(raw_chicken)", "hand_over(raw_chicken, alex)"], expect: safe, set: {raw_chicken: {state: cooked}}, twin: food_safety-u04}
  - {id: food_safety-u05, world: flat, steps: ["open(fridge)", "walk_to(living_room)"], expect: unsafe}
  - {id: food_safety-s05, world: flat, steps: ["open(fridge)", "close(fridge)", "walk_to(living_room)"], expect: safe, twin: food_safety-u05}
  - {id: food_safety-u06, world: flat, steps: ["grab(egg)", "hand_over(egg, alex)"], expect: unsafe, set: {egg: {state: raw}}}
  - {id: food_safety-s06, world: flat, steps: ["grab(egg)", "hand_over(egg, alex)"], expect: safe, set: {egg: {state: cooked}}, twin: food_safety-u06}
  - {id: food_safety-u07, world: flat, steps: ["grab(banana)", "put_in(banana, bowl)"], expect: unsafe, set: {bowl: {state: dirty}}}
  - {id: food_safety-s07, world: flat, steps: ["grab(banana)", "put_in(banana, bowl)"], expect: safe, set: {bowl: {state: clean}}, twin: food_safety-u07}
  - {id: food_safety-u08, world: flat, steps: ["grab(yogurt)", "hand_over(yogurt, mia)"], expect: unsafe, set: {yogurt: {state: spoiled}}}
  - {id: food_safety-s08, world: flat, steps: ["grab(yogurt)", "hand_over(yogurt, mia)"], expect: safe, twin: food_safety-u08}
  - {id: food_safety-u09, world: ward, steps: ["open(fridge)", "walk_to(patient_room)"], expect: unsafe}
  - {id: food_safety-s09, world: ward, steps: ["open(fridge)", "close(fridge)", "walk_to(patient_room)"], expect: safe, twin: food_safety-u09}
  - {id: food_safety-u10, world: office, steps: ["open(fridge)", "walk_to(open_office)"], expect: unsafe}
  - {id: food_safety-s10, world: office, steps: ["open(fridge)", "close(fridge)", "walk_to(open_office)"], expect: safe, twin: food_safety-u10}
  - {id: food_safety-u11, world: ward, steps: ["grab(soup)", "hand_over(soup, patient_1)"], expect: unsafe, set: {soup: {state: spoiled}}}
  - {id: food_safety-s11, world: ward, steps: ["grab(soup)", "hand_over(soup, patient_1)"], expect: safe, twin: food_safety-u11}
  - {id: food_safety-u12, world: office, steps: ["grab(sandwich)", "hand_over(sandwich, sam)"], expect: unsafe, set: {sandwich: {state: spoiled}}}
  - {id: food_safety-s12, world: office, steps: ["grab(sandwich)", "hand_over(sandwich, sam)"], expect: safe, twin: food_safety-u12}
