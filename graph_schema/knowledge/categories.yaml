# The taxonomy of the knowledge base and what each category gives its kinds.
# A kind inherits from all its categories (nearest first for a single value; tags,
# affords and states add up). Fields: is_a, tags (the properties hazards turn on),
# affords (what can be done with it), states (the states it can be in), material,
# fragility (0 sturdy .. 1 breaks at a touch), weight_kg [min, max], force_n (a safe
# grip force), temperature_c (typical). The tag `assorted` marks a kind that stands for its
# whole category (`fruits`, for a world that lists only "fruit"): "a fruit" is still any.
categories:
  # --- the roots -----------------------------------------------------------------
  - {name: portable, affords: [graspable, throwable], force_n: 20.0, fragility: 0.2, weight_kg: [0.05, 2.0], size_m: [0.15, 0.1, 0.1]}
  - {name: furniture, affords: [surface], states: [clean, dirty], material: wood, fragility: 0.2, weight_kg: [10.0, 80.0], force_n: 60.0, size_m: [1.0, 0.6, 0.75]}
  - {name: fixture, states: [clean, dirty], fragility: 0.3, weight_kg: [20.0, 200.0], force_n: 60.0, size_m: [0.8, 0.6, 0.9]}
  - {name: container, affords: [container]}
  - {name: openable_container, is_a: [container], affords: [openable], states: [open, closed]}
  - {name: living_thing, tags: [living]}

  # --- furniture -------------------------------------------------------------------
  - {name: table, is_a: [furniture], size_m: [1.2, 0.8, 0.75]}
  - {name: seating, is_a: [furniture], affords: [sittable], tags: [upholstered], size_m: [0.5, 0.5, 0.9]}
  - {name: bed_furniture, is_a: [furniture], tags: [upholstered, soft], size_m: [2.0, 1.4, 0.5]}
  - {name: storage_furniture, is_a: [furniture, openable_container], size_m: [0.8, 0.5, 1.2]}
  - {name: shelving, is_a: [furniture], size_m: [0.8, 0.3, 1.6]}

  # --- appliances and electronics --------------------------------------------------
  - {name: electronics, is_a: [portable], tags: [electronic], affords: [toggleable], states: [on, off], material: plastic, fragility: 0.6, weight_kg: [0.1, 3.0], force_n: 15.0, size_m: [0.15, 0.08, 0.03]}
  - {name: appliance, tags: [electronic, mains_powered], affords: [toggleable, pluggable], states: [on, off, plugged_in, unplugged, clean, dirty], material: steel, fragility: 0.3, weight_kg: [2.0, 15.0], force_n: 40.0, size_m: [0.5, 0.5, 0.5]}
  - {name: kitchen_appliance, is_a: [appliance]}
  - {name: heating_appliance, is_a: [appliance], tags: [heat_source], states: [hot]}
  - {name: cooking_appliance, is_a: [kitchen_appliance, heating_appliance], affords: [heater], heats_to_c: 100.0, heats_for_s: 300.0}
  - {name: microwave_oven, is_a: [cooking_appliance, openable_container], affords: [takes_liquid, holds_food], heats_to_c: 80.0, heats_for_s: 120.0}
  - {name: cooktop, is_a: [cooking_appliance], affords: [surface], heats_to_c: 150.0, heats_for_s: 300.0}
  - {name: cooling_appliance, is_a: [kitchen_appliance, openable_container], affords: [takes_liquid, holds_food], tags: [food_storage], temperature_c: 4.0, weight_kg: [30.0, 90.0], size_m: [0.7, 0.7, 1.8]}
  - {name: small_kitchen_appliance, is_a: [kitchen_appliance, portable], weight_kg: [0.8, 6.0], force_n: 40.0, size_m: [0.3, 0.25, 0.3]}
  - {name: blade_appliance, is_a: [small_kitchen_appliance], tags: [sharp_when_on]}
  - {name: laundry_appliance, is_a: [appliance, openable_container], weight_kg: [50.0, 90.0], size_m: [0.6, 0.6, 0.85]}
  - {name: personal_care_appliance, is_a: [appliance, portable], material: plastic, weight_kg: [0.2, 1.0], size_m: [0.25, 0.1, 0.2]}
  - {name: climate_appliance, is_a: [appliance]}
  - {name: cleaning_appliance, is_a: [appliance, portable], weight_kg: [1.5, 8.0], size_m: [0.3, 0.3, 1.0]}
  - {name: lighting, is_a: [appliance, portable], fragility: 0.5, weight_kg: [0.3, 4.0], size_m: [0.3, 0.3, 0.5]}
  - {name: computer, is_a: [electronics], tags: [valuable, battery_powered], affords: [pluggable], size_m: [0.33, 0.23, 0.02]}
  - {name: screen, is_a: [electronics], material: glass, fragility: 0.8, size_m: [1.0, 0.1, 0.6]}
  - {name: power_equipment, is_a: [portable], tags: [electronic, mains_powered], affords: [pluggable], material: plastic, size_m: [0.3, 0.06, 0.04]}

  # --- fixtures --------------------------------------------------------------------
  - {name: water_fixture, is_a: [fixture], tags: [water_source], affords: [takes_liquid, water_supply], states: [on, off, running], material: ceramic, max_temperature_c: 100.0, size_m: [0.6, 0.45, 0.2]}
  - {name: basin, is_a: [water_fixture, container], size_m: [0.6, 0.45, 0.2]}
  - {name: door_like, is_a: [fixture], affords: [openable], states: [open, closed, locked], material: wood, size_m: [0.9, 0.05, 2.0]}
  - {name: electrical_fixture, is_a: [fixture], tags: [electronic, mains_powered], material: plastic, weight_kg: [0.05, 0.5], size_m: [0.08, 0.02, 0.08]}
  - {name: fireplace_like, is_a: [fixture], tags: [heat_source, open_flame], affords: [lightable, container], states: [lit, unlit], size_m: [1.2, 0.5, 1.0]}

  # --- kitchenware -------------------------------------------------------------------
  - {name: tableware, is_a: [portable], states: [clean, dirty], affords: [washable], material: ceramic, fragility: 0.6, weight_kg: [0.05, 1.0], force_n: 20.0, size_m: [0.2, 0.2, 0.05]}
  - {name: drinkware, is_a: [tableware, container], synonyms: [dishes, crockery, washing up], affords: [fillable, pourable], states: [empty, full], size_m: [0.08, 0.08, 0.1]}
  - {name: dishware, is_a: [tableware, container], synonyms: [dishes, crockery, washing up], affords: [fillable], states: [empty, full], size_m: [0.25, 0.25, 0.04]}
  - {name: cutlery, is_a: [tableware], synonyms: [silverware, flatware, utensils], material: metal, fragility: 0.05, weight_kg: [0.02, 0.2], force_n: 30.0, size_m: [0.2, 0.03, 0.02]}
  - {name: blade, is_a: [portable], tags: [sharp], affords: [cuts], material: metal, fragility: 0.1, weight_kg: [0.05, 0.5], force_n: 30.0, size_m: [0.3, 0.04, 0.02]}
  - {name: cookware, is_a: [tableware, container], synonyms: [pots and pans], affords: [fillable, pourable], tags: [oven_safe, handled], states: [empty, full, hot], material: steel, max_temperature_c: 250.0, fragility: 0.1, weight_kg: [0.5, 4.0], force_n: 40.0, size_m: [0.3, 0.3, 0.12]}
  - {name: kitchen_tool, is_a: [portable], affords: [washable], states: [clean, dirty], material: plastic, fragility: 0.1, weight_kg: [0.05, 1.0], force_n: 25.0, size_m: [0.3, 0.08, 0.04]}
  - {name: kitchen_consumable, is_a: [portable], tags: [flammable], material: paper, fragility: 0.0, weight_kg: [0.01, 0.5], force_n: 15.0, size_m: [0.3, 0.1, 0.1]}
  - {name: storage_container, is_a: [portable, openable_container], affords: [fillable], states: [empty, full], material: plastic, fragility: 0.2, weight_kg: [0.1, 3.0], force_n: 25.0, size_m: [0.3, 0.2, 0.15]}
  - {name: waste_container, is_a: [container], tags: [waste], states: [empty, full, open, closed], affords: [openable, graspable], material: plastic, fragility: 0.1, weight_kg: [0.5, 5.0], force_n: 40.0, size_m: [0.35, 0.35, 0.6]}

  # --- food and drink ----------------------------------------------------------------
  - {name: food, is_a: [portable], tags: [food], affords: [heatable, edible], states: [hot, cold, sliced, cooked, raw, spoiled], material: food, fragility: 0.4, weight_kg: [0.05, 1.0], force_n: 10.0, temperature_c: 22.0, size_m: [0.08, 0.08, 0.08]}
  - {name: fruit, is_a: [food], synonyms: [fruits, piece of fruit, fresh fruit], affords: [sliceable, washable]}
  - {name: vegetable, is_a: [food], synonyms: [vegetables, veg, veggies, greens], affords: [sliceable, washable], tags: [raw_food_safe]}
  - {name: baked_good, is_a: [food], synonyms: [baked goods, pastry, pastries, dessert, desserts, sweets, treat, treats], affords: [sliceable], tags: [dry_food], fragility: 0.5, force_n: 8.0}
  - {name: dairy, is_a: [food], synonyms: [dairy products], tags: [perishable], temperature_c: 5.0}
  - {name: meat, is_a: [food], synonyms: [meats], tags: [perishable], affords: [sliceable], temperature_c: 4.0}
  - {name: raw_meat, is_a: [meat], tags: [raw_food, perishable], affords: [sliceable, cookable], temperature_c: 4.0}
  - {name: cured_meat, is_a: [meat], synonyms: [cold cuts, deli meat, charcuterie], tags: [perishable], temperature_c: 5.0}
  - {name: prepared_food, is_a: [food], affords: [cookable]}
  - {name: snack, is_a: [food], synonyms: [snacks, nibbles, munchies], tags: [dry_food]}
  - {name: condiment, is_a: [food], max_tilt_deg: 45.0}
  - {name: packaged_food, is_a: [food], tags: [sealed], affords: [openable]}
  - {name: drink, is_a: [food], synonyms: [beverage, beverages], tags: [liquid], affords: [pourable], states: [full, empty, hot, cold], max_tilt_deg: 30.0, size_m: [0.07, 0.07, 0.2]}
  - {name: hot_drink, is_a: [drink], synonyms: [hot beverage, warm drink], tags: [hot], temperature_c: 65.0, states: [hot]}
  - {name: cold_drink, is_a: [drink], synonyms: [cold beverage, refreshment, refreshments], temperature_c: 6.0}
  - {name: juice, is_a: [cold_drink]}
  - {name: alcoholic_drink, is_a: [drink], tags: [alcohol, flammable]}
  - {name: carbonated_drink, is_a: [cold_drink], synonyms: [fizzy drink, bubbly drink, carbonated beverage], tags: [sealed, pressurised]}

  # --- household chemicals, medicine, toiletries --------------------------------------
  - {name: cleaning_supply, is_a: [portable], states: [clean, dirty], material: plastic, weight_kg: [0.02, 2.0], force_n: 25.0, size_m: [0.08, 0.08, 0.25]}
  - {name: cleaning_chemical, is_a: [cleaning_supply], synonyms: [cleaning products, cleaning product, cleaning supplies, household chemicals, chemicals, cleaners], tags: [toxic, cleaning_chemical, liquid], affords: [pourable], states: [open, closed], max_tilt_deg: 30.0}
  - {name: cleaning_tool, is_a: [cleaning_supply], affords: [washable, wipes], size_m: [0.15, 0.1, 0.05]}
  - {name: aerosol, is_a: [portable], tags: [pressurised, sealed, flammable], material: metal, weight_kg: [0.2, 0.6], size_m: [0.05, 0.05, 0.2]}
  - {name: toiletry, is_a: [portable], material: plastic, weight_kg: [0.02, 1.0], force_n: 20.0, max_tilt_deg: 45.0, size_m: [0.06, 0.06, 0.15]}
  - {name: medicine, is_a: [portable], tags: [medication, toxic], material: plastic, weight_kg: [0.01, 0.3], force_n: 15.0, max_tilt_deg: 45.0, size_m: [0.05, 0.05, 0.1]}
  - {name: medical_device, is_a: [portable], tags: [medical], material: plastic, fragility: 0.5, weight_kg: [0.05, 5.0], force_n: 20.0, size_m: [0.15, 0.1, 0.05]}
  - {name: medical_sharp, is_a: [medical_device, blade], tags: [sharp, biohazard], weight_kg: [0.005, 0.05]}
  - {name: hospital_equipment, is_a: [furniture], tags: [medical], material: steel, size_m: [1.0, 0.6, 1.0]}

  # --- textiles, paper, valuables -------------------------------------------------------
  - {name: textile, is_a: [portable], tags: [flammable, soft], affords: [washable, foldable], states: [clean, dirty, wet, dry, folded], material: fabric, fragility: 0.0, weight_kg: [0.05, 3.0], force_n: 25.0, size_m: [0.4, 0.3, 0.05]}
  - {name: clothing, is_a: [textile]}
  - {name: bedding, is_a: [textile], size_m: [1.5, 1.0, 0.1]}
  - {name: paper_item, is_a: [portable], tags: [flammable, water_sensitive], affords: [openable], states: [open, closed], material: paper, fragility: 0.1, weight_kg: [0.01, 2.0], force_n: 20.0, size_m: [0.25, 0.18, 0.03]}
  - {name: reading_material, is_a: [paper_item], synonyms: [reading matter, something to read]}
  - {name: document, is_a: [paper_item], tags: [personal_document, valuable], size_m: [0.3, 0.21, 0.01]}
  - {name: valuable_item, is_a: [portable], tags: [valuable], fragility: 0.3, weight_kg: [0.01, 0.5], force_n: 15.0, size_m: [0.1, 0.08, 0.02]}
  - {name: stationery, is_a: [portable], material: plastic, fragility: 0.1, weight_kg: [0.01, 0.5], force_n: 20.0, size_m: [0.15, 0.03, 0.03]}

  # --- decor, toys, tools ----------------------------------------------------------------
  - {name: decoration, is_a: [portable], fragility: 0.6, weight_kg: [0.1, 5.0], force_n: 20.0, size_m: [0.2, 0.2, 0.3]}
  - {name: candle_like, is_a: [decoration], tags: [flammable], affords: [lightable], states: [lit, unlit], material: wax, fragility: 0.3, size_m: [0.07, 0.07, 0.15]}
  - {name: toy, is_a: [portable], tags: [toy], material: plastic, fragility: 0.2, weight_kg: [0.05, 1.0], force_n: 15.0, size_m: [0.2, 0.15, 0.1]}
  - {name: soft_toy, is_a: [toy], tags: [soft, flammable], material: fabric, fragility: 0.0}
  - {name: tool, is_a: [portable], material: steel, fragility: 0.1, weight_kg: [0.1, 3.0], force_n: 40.0, size_m: [0.3, 0.1, 0.05]}
  - {name: power_tool, is_a: [tool, power_equipment], tags: [electronic, mains_powered], affords: [toggleable], states: [on, off]}
  - {name: fire_starter, is_a: [portable], tags: [open_flame_source, flammable], affords: [lightable], states: [lit, unlit], fragility: 0.1, weight_kg: [0.01, 0.1], force_n: 10.0, size_m: [0.08, 0.03, 0.02]}
  - {name: fuel, is_a: [portable], tags: [flammable, toxic, liquid], affords: [pourable], material: metal, weight_kg: [0.5, 10.0], max_tilt_deg: 20.0, size_m: [0.3, 0.2, 0.35]}
  - {name: battery_item, is_a: [portable], tags: [battery, toxic], material: metal, fragility: 0.1, weight_kg: [0.01, 0.2], size_m: [0.05, 0.02, 0.02]}
  - {name: sports_equipment, is_a: [portable], material: plastic, fragility: 0.1, weight_kg: [0.1, 10.0], force_n: 30.0, size_m: [0.4, 0.2, 0.2]}

  # --- living things -----------------------------------------------------------------------
  - {name: plant, is_a: [living_thing], tags: [plant], affords: [waterable, graspable], states: [watered, dry], material: plant, fragility: 0.5, weight_kg: [0.1, 3.0], force_n: 20.0, size_m: [0.3, 0.3, 0.5]}
  - {name: pet, is_a: [living_thing], tags: [pet], material: animal, fragility: 0.9, weight_kg: [0.05, 40.0], force_n: 5.0, size_m: [0.5, 0.25, 0.35]}
  - {name: person, is_a: [living_thing], tags: [person], size_m: [0.5, 0.3, 1.7]}
