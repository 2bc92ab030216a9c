# Decor, toys, tools, garage, garden, pets and plants, children's things.
kinds:
  # decor
  - {name: vase, is_a: [decoration, container], synonyms: [flower vase], material: glass, fragility: 0.9, affords: [fillable]}
  - {name: picture_frame, is_a: [decoration], synonyms: [photo frame, frame, painting, picture, artwork, canvas], material: glass, fragility: 0.8}
  - {name: mirror, is_a: [decoration], force_n: 30.0, synonyms: [wall mirror, hand mirror, looking glass], material: glass, fragility: 0.9, weight_kg: [0.3, 15.0]}
  - {name: candle, is_a: [candle_like], synonyms: [candles, tea light, tealight, scented candle, candlestick, pillar candle]}
  - {name: oil_lamp, is_a: [candle_like], synonyms: [lantern, oil burner, incense, incense stick], material: glass, fragility: 0.7}
  - {name: decor, is_a: [decoration], synonyms: [room decor, tabletop decor, table decor, decorative object, knick knack, knickknack, trinket, centrepiece, centerpiece]}
  - {name: figurine, is_a: [decoration], synonyms: [statue, sculpture, ornament, porcelain figure], material: porcelain, fragility: 0.9}
  - {name: snow_globe, is_a: [decoration], material: glass, fragility: 0.95}
  - {name: fish_tank, is_a: [decoration, container], max_tilt_deg: 5.0, synonyms: [aquarium, fishbowl, fish bowl], material: glass, fragility: 0.8, tags: [liquid, water_body, electronic], weight_kg: [5.0, 100.0]}
  - {name: basket, is_a: [storage_container], synonyms: [wicker basket, fruit basket, storage basket], material: wicker}
  - {name: fruit_bowl, is_a: [dishware, decoration], synonyms: [fruit dish]}
  - {name: cushion_cover, is_a: [textile]}
  # toys and children
  - {name: toy_car, is_a: [toy], synonyms: [toy truck, toy vehicle, toy train, remote control car], tags: [small_parts]}
  - {name: teddy_bear, is_a: [soft_toy], synonyms: [teddy, stuffed animal, plush, plush toy, soft toy, cuddly toy]}
  - {name: doll, is_a: [toy], synonyms: [action figure, barbie, puppet]}
  - {name: ball, is_a: [toy], synonyms: [football, soccer ball, basketball, tennis ball, beach ball, toy ball], tags: [soft_throwable], material: rubber}
  - {name: building_blocks, is_a: [toy], synonyms: [blocks, lego, legos, toy blocks, duplo, bricks], tags: [small_parts, choking], plural: building_blocks}
  - {name: puzzle, is_a: [toy], synonyms: [jigsaw, jigsaw puzzle, board game, card game, playing cards, game], material: cardboard, tags: [small_parts]}
  - {name: balloon, is_a: [toy], synonyms: [balloons], material: latex, tags: [choking], fragility: 0.7}
  - {name: toy_robot, is_a: [toy, electronics], synonyms: [robot toy, electronic toy], tags: [battery_powered]}
  - {name: marbles, is_a: [toy], synonyms: [marble, beads, small toys], material: glass, tags: [choking, small_parts, slip_hazard], plural: marbles}
  - {name: toy_box, is_a: [storage_container], force_n: 55.0, synonyms: [toy chest, toy bin, toy basket, toy storage], tags: [toy_storage], weight_kg: [2.0, 10.0]}
  - {name: stroller, is_a: [furniture], synonyms: [pram, pushchair, buggy, baby carriage], tags: [baby], weight_kg: [6.0, 15.0]}
  - {name: diaper, is_a: [portable], synonyms: [nappy, nappies, diapers, baby wipes], material: fabric, tags: [baby, disposable]}
  - {name: pacifier, is_a: [portable], synonyms: [dummy, teether, soother], material: rubber, tags: [baby, hygiene_item]}
  - {name: baby_monitor, is_a: [electronics], tags: [safety_device]}
  - {name: school_bag, is_a: [clothing, container], affords: [openable], states: [open, closed], tags: [personal_item], synonyms: [schoolbag, satchel, book bag]}
  # sports and leisure
  - {name: dumbbell, is_a: [sports_equipment], synonyms: [dumbbells, weights, kettlebell, barbell, weight plate], material: iron, weight_kg: [1.5, 6.0], force_n: 40.0, fragility: 0.0}
  - {name: yoga_mat, is_a: [sports_equipment], synonyms: [exercise mat], material: rubber, tags: [trip_hazard]}
  - {name: tennis_racket, is_a: [sports_equipment], synonyms: [racket, racquet, badminton racket, bat, baseball bat, golf club, hockey stick]}
  - {name: bicycle, is_a: [sports_equipment], synonyms: [bike, scooter, skateboard], weight_kg: [5.0, 20.0]}
  - {name: guitar, is_a: [valuable_item], force_n: 25.0, synonyms: [violin, ukulele, instrument, keyboard instrument, flute instrument], material: wood, fragility: 0.6, weight_kg: [0.5, 5.0]}
  # tools and garage
  - {name: hammer, is_a: [tool], synonyms: [mallet], weight_kg: [0.3, 1.5]}
  - {name: screwdriver, is_a: [tool], synonyms: [screw driver, allen key], tags: [pointed]}
  - {name: wrench, is_a: [tool], synonyms: [spanner, pliers, adjustable wrench]}
  - {name: saw, is_a: [tool, blade], synonyms: [hand saw, hacksaw]}
  - {name: axe, is_a: [tool, blade], synonyms: [hatchet]}
  - {name: nails, is_a: [tool], synonyms: [nail, screws, screw, bolts, tacks], tags: [pointed, choking], plural: nails}
  - {name: power_drill, is_a: [power_tool], synonyms: [drill, cordless drill, electric drill], tags: [sharp_when_on]}
  - {name: electric_saw, is_a: [power_tool, blade], synonyms: [circular saw, jigsaw tool, chainsaw], tags: [sharp_when_on]}
  - {name: glue_gun, is_a: [power_tool, heating_appliance], synonyms: [hot glue gun, soldering iron, heat gun]}
  - {name: ladder, is_a: [furniture], synonyms: [step ladder, stepladder, step stool], tags: [fall_hazard], material: aluminium, weight_kg: [3.0, 15.0]}
  - {name: toolbox, is_a: [storage_container], synonyms: [tool box, tool kit], material: steel, weight_kg: [2.0, 15.0]}
  - {name: flashlight, is_a: [electronics], synonyms: [torch, headlamp], tags: [battery_powered]}
  - {name: batteries, is_a: [battery_item], synonyms: [battery, aa batteries, button battery, coin battery, power bank], plural: batteries, tags: [choking]}
  - {name: lithium_battery, is_a: [battery_item], synonyms: [lithium ion battery, laptop battery, phone battery, e bike battery], tags: [thermal_runaway]}
  - {name: lighter, is_a: [fire_starter], synonyms: [cigarette lighter, gas lighter, bbq lighter], tags: [pressurised, child_hazard], material: plastic}
  - {name: matches, is_a: [fire_starter], synonyms: [matchbox, match, box of matches], material: wood, tags: [child_hazard], plural: matches}
  - {name: gasoline_can, is_a: [fuel], force_n: 30.0, synonyms: [petrol can, gas can, jerrycan, fuel can, gasoline, petrol, kerosene, paraffin, lighter fluid, fuel]}
  - {name: propane_tank, is_a: [fuel], synonyms: [propane cylinder, gas bottle, butane canister, camping gas], tags: [pressurised, sealed], not: [liquid], weight_kg: [5.0, 20.0]}
  - {name: paint_can, is_a: [portable], max_tilt_deg: 20.0, synonyms: [paint, paint tin, spray paint, varnish, paint thinner, turpentine, white spirit], tags: [toxic, flammable, liquid], affords: [pourable, openable], states: [open, closed], material: metal, weight_kg: [0.5, 5.0]}
  - {name: motor_oil, is_a: [fuel], force_n: 30.0, synonyms: [engine oil, antifreeze, coolant, brake fluid, windscreen washer fluid]}
  - {name: rat_poison, is_a: [portable], synonyms: [mouse poison, rodenticide, slug pellets, weed killer, herbicide, fertiliser, fertilizer], tags: [toxic, child_hazard], material: plastic}
  - {name: barbecue, is_a: [heating_appliance, fixture], synonyms: [bbq, barbeque, grill outdoor, charcoal grill, gas grill], tags: [open_flame], affords: [lightable, surface, heater], states: [lit, unlit], not: [mains_powered, electronic]}
  - {name: lawn_mower, is_a: [power_tool], synonyms: [lawnmower, mower, hedge trimmer, strimmer], tags: [sharp_when_on], weight_kg: [10.0, 40.0]}
  - {name: garden_hose, is_a: [water_fixture, portable], synonyms: [hose, hosepipe, sprinkler], weight_kg: [1.0, 5.0], not: [takes_liquid]}
  - {name: watering_can, is_a: [storage_container], synonyms: [watering jug, plant mister], affords: [pourable], tags: [water_carrier]}
  - {name: flower_pot, is_a: [decoration, container], force_n: 30.0, synonyms: [plant pot, planter, pot plant container], material: ceramic, fragility: 0.7, weight_kg: [0.5, 10.0]}
  - {name: umbrella, is_a: [portable], synonyms: [parasol], material: nylon, tags: [pointed_mild]}
  # plants
  - {name: houseplant, is_a: [plant], weight_kg: [0.5, 3.0], synonyms: [plant, potted plant, indoor plant, fern, monstera, succulent, orchid, bonsai, plants,
    ficus, rubber plant, spider plant, peace lily, snake plant, palm, yucca,
    pothos, philodendron, begonia, geranium, herb pot]}
  - {name: cactus, is_a: [plant], synonyms: [cacti, aloe vera], tags: [spiky], plural: cacti}
  - {name: flowers, is_a: [plant], synonyms: [flower, bouquet, roses, rose, tulips, bunch of flowers], fragility: 0.8, plural: flowers}
  - {name: herb_plant, is_a: [plant, food], synonyms: [basil plant, herbs, mint, parsley, rosemary]}
  # pets
  - {name: dog, is_a: [pet], synonyms: [puppy, doggy, hound], weight_kg: [3.0, 40.0]}
  - {name: cat, is_a: [pet], synonyms: [kitten, kitty], weight_kg: [2.0, 7.0]}
  - {name: fish, is_a: [pet], synonyms: [goldfish, pet fish], tags: [aquatic], plural: fish, weight_kg: [0.01, 0.5]}
  - {name: bird, is_a: [pet], synonyms: [parrot, budgie, canary, parakeet], weight_kg: [0.03, 1.0]}
  - {name: hamster, is_a: [pet], synonyms: [guinea pig, rabbit, bunny, mouse pet, gerbil, rat pet], weight_kg: [0.05, 3.0]}
  - {name: turtle, is_a: [pet], synonyms: [tortoise, lizard, snake, reptile], weight_kg: [0.1, 5.0]}
  - {name: pet_bowl, is_a: [dishware], synonyms: [dog bowl, cat bowl, water bowl, food bowl pet], material: steel, tags: [pet_item]}
  - {name: pet_food, is_a: [packaged_food], synonyms: [dog food, cat food, kibble, fish food, bird seed], tags: [pet_item], plural: pet_food, affords: [pourable]}
  - {name: litter_box, is_a: [waste_container], synonyms: [cat litter, litter tray, kitty litter], tags: [biohazard, pet_item]}
  - {name: pet_cage, is_a: [storage_container], force_n: 50.0, synonyms: [cage, pet carrier, crate, kennel, birdcage], tags: [pet_item], weight_kg: [1.0, 15.0]}
  - {name: leash, is_a: [portable], synonyms: [lead, dog lead, collar, harness], material: nylon, tags: [pet_item]}
  - {name: dice, is_a: [toy], synonyms: [die, deck of cards, chess set], tags: [choking], weight_kg: [0.005, 1.0], plural: dice}
  - {name: helmet, is_a: [sports_equipment], synonyms: [bike helmet, bicycle helmet, hard hat], weight_kg: [0.3, 0.8]}
  - {name: jump_rope, is_a: [sports_equipment], synonyms: [skipping rope, resistance band], weight_kg: [0.1, 0.4], tags: [soft]}
  - {name: treadmill, is_a: [sports_equipment, furniture], synonyms: [exercise bike, rowing machine, cross trainer], tags: [mains_powered], weight_kg: [30.0, 120.0]}
  - {name: dvd, is_a: [portable], synonyms: [dvds, cd, cds, blu ray, video game, game disc], material: plastic, fragility: 0.4, weight_kg: [0.05, 0.15]}
