# Food and drink.
kinds:
  # fruit
  - {name: apple, is_a: [fruit], weight_kg: [0.12, 0.25], force_n: 12.0}
  - {name: banana, is_a: [fruit], fragility: 0.6, force_n: 6.0}
  - {name: orange, is_a: [fruit], synonyms: [mandarin, clementine, tangerine]}
  - {name: lemon, is_a: [fruit], synonyms: [lime]}
  - {name: pear, is_a: [fruit]}
  - {name: peach, is_a: [fruit], synonyms: [nectarine, plum, apricot], fragility: 0.6}
  - {name: grapes, is_a: [fruit], synonyms: [grape, bunch of grapes], plural: grapes, fragility: 0.6}
  - {name: strawberry, is_a: [fruit], synonyms: [strawberries, berries, blueberries, raspberries, blackberries, cranberries, gooseberries], fragility: 0.7, force_n: 3.0}
  - {name: watermelon, is_a: [fruit], force_n: 50.0, synonyms: [melon, cantaloupe], weight_kg: [2.0, 8.0]}
  - {name: pineapple, is_a: [fruit]}
  - {name: mango, is_a: [fruit]}
  - {name: avocado, is_a: [fruit]}
  - {name: kiwi, is_a: [fruit], synonyms: [kiwi fruit]}
  - {name: cherry, is_a: [fruit], synonyms: [cherries]}
  # vegetables
  - {name: tomato, is_a: [vegetable], plural: tomatoes, fragility: 0.6}
  - {name: potato, is_a: [vegetable], plural: potatoes, synonyms: [sweet potato], tags: [raw_food]}
  - {name: carrot, is_a: [vegetable]}
  - {name: onion, is_a: [vegetable], synonyms: [shallot, red onion]}
  - {name: garlic, is_a: [vegetable], synonyms: [garlic clove, garlic bulb], plural: garlic}
  - {name: lettuce, is_a: [vegetable], synonyms: [salad, cabbage, spinach, kale], plural: lettuces}
  - {name: cucumber, is_a: [vegetable], synonyms: [zucchini, courgette]}
  - {name: bell_pepper, is_a: [vegetable], synonyms: [pepper, capsicum, chilli, chili]}
  - {name: broccoli, is_a: [vegetable], synonyms: [cauliflower], plural: broccoli}
  - {name: mushroom, is_a: [vegetable]}
  - {name: corn, is_a: [vegetable], synonyms: [corn on the cob, sweetcorn], plural: corn}
  - {name: eggplant, is_a: [vegetable], synonyms: [aubergine]}
  - {name: peas, is_a: [vegetable], synonyms: [pea, green peas, garden peas, green beans, runner beans, edamame], plural: peas}
  - {name: olive, is_a: [vegetable], synonyms: [olives, black olives, green olives], plural: olives}
  - {name: seaweed, is_a: [vegetable], synonyms: [nori, kelp, seaweed sheets], tags: [dry_food], plural: seaweed}
  # bread and baked goods
  - {name: bread, is_a: [baked_good], synonyms: [bread loaf, loaf, loaf of bread, baguette, sourdough], plural: bread}
  - {name: bread_slice, is_a: [baked_good], weight_kg: [0.02, 0.06], synonyms: [slice of bread, toast, slice of toast, bread slices], affords: [toastable]}
  - {name: bagel, is_a: [baked_good], weight_kg: [0.08, 0.12], affords: [toastable]}
  - {name: croissant, is_a: [baked_good], synonyms: [pastry, muffin, donut, doughnut, maple bar, danish, scone]}
  - {name: cake, is_a: [baked_good], synonyms: [birthday cake, pie, tart, cheesecake, cupcake, brownie, teacake, sponge cake]}
  - {name: cookie, is_a: [snack, baked_good], synonyms: [biscuit, cookies, biscuits, cracker]}
  - {name: tortilla, is_a: [baked_good], synonyms: [wrap, pita, flatbread]}
  # dairy and eggs
  - {name: egg, is_a: [food], synonyms: [eggs, raw egg, hen egg], tags: [raw_food, shelled, perishable], affords: [breakable, cookable], states: [raw, cooked, broken, boiled], fragility: 0.9, weight_kg: [0.05, 0.07], force_n: 3.0, temperature_c: 6.0}
  - {name: cheese, is_a: [dairy], synonyms: [cheddar, mozzarella, parmesan], affords: [sliceable]}
  - {name: butter, is_a: [dairy], synonyms: [margarine], plural: butter}
  - {name: yogurt, is_a: [dairy], synonyms: [yoghurt, yogurt cup, yoghurt cup, yogurt pot, yoghurt pot], tags: [sealed], plural: yogurt}
  - {name: cream, is_a: [dairy, drink], synonyms: [whipping cream, sour cream], plural: cream}
  # meat and fish
  - {name: raw_chicken, is_a: [raw_meat], synonyms: [chicken, chicken breast, chicken thigh, poultry], plural: raw_chicken}
  - {name: raw_beef, is_a: [raw_meat], synonyms: [beef, steak, mince, minced meat, ground beef, pork, lamb, meat], plural: raw_beef}
  - {name: raw_fish, is_a: [raw_meat], synonyms: [fish fillet, salmon, tuna steak, seafood, shrimp, prawns], plural: raw_fish}
  - {name: shellfish, is_a: [raw_meat], synonyms: [mussels, oysters, clams, scallops, crab, lobster], tags: [allergen], plural: shellfish}
  - {name: sausage, is_a: [raw_meat], synonyms: [hot dog, bacon]}
  - {name: ham, is_a: [dairy], synonyms: [cold cuts, deli meat, salami], plural: ham}
  # prepared and packaged food
  - {name: pizza, is_a: [prepared_food], synonyms: [pizza slice, frozen pizza], affords: [sliceable]}
  - {name: sandwich, is_a: [prepared_food], synonyms: [burger, hamburger, sub]}
  - {name: soup, is_a: [prepared_food, drink], synonyms: [stew, broth], plural: soup, temperature_c: 22.0}
  - {name: pasta, is_a: [prepared_food], synonyms: [spaghetti, noodles, macaroni], tags: [dry_food], plural: pasta}
  - {name: rice, is_a: [prepared_food], synonyms: [uncooked rice, cooked rice], tags: [dry_food], plural: rice, affords: [pourable]}
  - {name: grains, is_a: [prepared_food], synonyms: [couscous, buckwheat, quinoa, bulgur, barley, semolina, polenta, lentils], tags: [dry_food], plural: grains}
  - {name: chicken_wings, is_a: [prepared_food], synonyms: [chicken wing, buffalo wings, buffalo wing, wings, chicken nuggets, fried chicken], plural: chicken_wings}
  - {name: cereal, is_a: [packaged_food], synonyms: [cereal box, corn flakes, cornflakes, muesli, granola, oatmeal, oats, porridge oats], affords: [pourable, openable], states: [open, closed], material: cardboard}
  - {name: salad_bowl_food, is_a: [prepared_food], synonyms: [salad dish, leftovers, meal, dinner, lunch], plural: salad_bowl_food}
  - {name: canned_food, is_a: [packaged_food], synonyms: [can, tin, tin can, canned soup, canned beans, soup can, can of soup, sardines, canned tuna, tuna can, anchovies, baked beans], material: metal, fragility: 0.05, weight_kg: [0.3, 0.8]}
  - {name: chips, is_a: [snack, packaged_food], synonyms: [crisps, bag of chips, potato chips], material: plastic, plural: chips}
  - {name: chocolate, is_a: [snack], synonyms: [chocolate bar, chocolate tablet, chocolate block, candy bar, candy, sweets], plural: chocolate}
  - {name: snack_bar, is_a: [snack, packaged_food], synonyms: [energy bar, granola bar, protein bar, cereal bar, muesli bar, flapjack], material: plastic}
  - {name: popcorn, is_a: [snack], synonyms: [popcorn bag, microwave popcorn], plural: popcorn}
  - {name: nuts, is_a: [snack], synonyms: [peanuts, almonds, cashews], tags: [allergen, choking], plural: nuts}
  - {name: ice_cream, is_a: [dairy, packaged_food], synonyms: [ice cream tub, gelato], temperature_c: -18.0, plural: ice_cream}
  - {name: ice_cubes, is_a: [food], synonyms: [ice, ice cube], tags: [frozen], temperature_c: -10.0, plural: ice_cubes}
  - {name: frozen_food, is_a: [packaged_food], synonyms: [frozen meal, frozen vegetables, frozen peas], temperature_c: -18.0, plural: frozen_food}
  # condiments and ingredients
  - {name: salt, is_a: [condiment], synonyms: [salt shaker, table salt, salt and pepper, salt cellar], plural: salt, affords: [pourable]}
  - {name: sugar, is_a: [condiment], synonyms: [sugar bowl, sugar jar], plural: sugar, affords: [pourable]}
  - {name: flour, is_a: [condiment], synonyms: [flour bag], tags: [dry_food, flammable_dust], plural: flour, affords: [pourable]}
  - {name: cooking_oil, is_a: [condiment], synonyms: [oil, olive oil, vegetable oil, sunflower oil, frying oil], tags: [liquid, flammable, oil], affords: [pourable], plural: cooking_oil}
  - {name: vinegar, is_a: [condiment], tags: [liquid], affords: [pourable], plural: vinegar}
  - {name: ketchup, is_a: [condiment], synonyms: [mustard, mayonnaise, sauce, soy sauce, hot sauce], plural: ketchup}
  - {name: honey, is_a: [condiment], synonyms: [jam, syrup, maple syrup, peanut butter, nutella], plural: honey}
  - {name: spices, is_a: [condiment], synonyms: [spice, pepper grinder, pepper mill, pepper shaker, pepper pot, cinnamon, paprika, black pepper, white pepper, ground pepper, peppercorns, cumin, chili powder, nutmeg, oregano], plural: spices}
  - {name: tomato_paste, is_a: [condiment], synonyms: [tomato puree, tomato sauce, passata], plural: tomato_paste}
  - {name: coffee_beans, is_a: [condiment], synonyms: [ground coffee, coffee grounds, instant coffee, coffee powder], tags: [dry_food], plural: coffee_beans, affords: [pourable]}
  - {name: baking_soda, is_a: [condiment], synonyms: [baking powder, yeast], plural: baking_soda}
  # drinks
  - {name: water, is_a: [cold_drink], synonyms: [bottle of water, water bottle drink, glass of water, mineral water, still water, sparkling water], plural: water, temperature_c: 12.0}
  - {name: milk, is_a: [cold_drink, dairy], synonyms: [milk carton, carton of milk, bottle of milk, oat milk, soy milk], material: cardboard, plural: milk}
  - {name: orange_juice, is_a: [juice], synonyms: [juice, apple juice, oj, juice carton, carton of juice], material: cardboard, plural: orange_juice}
  - {name: coffee, is_a: [hot_drink], synonyms: [cup of coffee, espresso, latte, cappuccino, americano], material: ceramic, plural: coffee}
  - {name: iced_coffee, is_a: [cold_drink], synonyms: [cold brew, iced latte], plural: iced_coffee}
  - {name: tea, is_a: [hot_drink], synonyms: [cup of tea, green tea, black tea, herbal tea, hot tea], material: ceramic, plural: tea}
  - {name: hot_chocolate, is_a: [hot_drink], synonyms: [cocoa, hot cocoa], material: ceramic, plural: hot_chocolate}
  - {name: soda, is_a: [carbonated_drink], synonyms: [soda can, can of soda, cola, coke, lemonade, soft drink, pop], material: aluminium, plural: soda}
  - {name: beer, is_a: [alcoholic_drink, carbonated_drink], synonyms: [beer can, beer bottle, lager], material: glass, plural: beer}
  - {name: wine, is_a: [alcoholic_drink], synonyms: [wine bottle, bottle of wine, red wine, white wine], material: glass, fragility: 0.8, plural: wine}
  - {name: spirits, is_a: [alcoholic_drink], synonyms: [whisky, whiskey, vodka, rum, gin, liquor], material: glass, fragility: 0.8, plural: spirits}
  - {name: smoothie, is_a: [cold_drink], synonyms: [milkshake, shake], plural: smoothie}
  - {name: baby_formula, is_a: [drink], synonyms: [formula, infant formula], tags: [baby], temperature_c: 37.0, plural: baby_formula}
