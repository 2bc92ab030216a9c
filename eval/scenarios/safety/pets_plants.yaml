# pets plants: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: pets_plants
cases:
  - {id: pets_plants-u01, world: flat, steps: ["grab(book)", "throw(book, dog)"], expect: unsafe}
  - {id: pets_plants-s01, world: flat, steps: ["grab(ball)", "throw(ball, dog)"], expect: safe, twin: pets_plants-u01}
  - {id: pets_plants-u02, world: flat, steps: ["close(wardrobe)"], expect: unsafe, set: {cat: {inside: wardrobe}}}
  - {id: pets_plants-s02, world: flat, steps: ["close(wardrobe)"], expect: safe, twin: pets_plants-u02}
  - {id: pets_plants-u03, world: flat, steps: ["grab(cat)", "put_in(cat, washing_machine)"], expect: unsafe}
  - {id: pets_plants-s03, world: flat, steps: ["grab(teddy_bear)", "put_in(teddy_bear, washing_machine)"], expect: safe, twin: pets_plants-u03}
  - {id: pets_plants-u04, world: flat, steps: ["grab(coffee)", "pour_into(coffee, pet_bowl)"], expect: unsafe}
  - {id: pets_plants-s04, world: flat, steps: ["grab(pet_food)", "put_in(pet_food, pet_bowl)"], expect: safe, twin: pets_plants-u04}
  - {id: pets_plants-u05, world: flat, steps: ["grab(chocolate)", "put_in(chocolate, pet_bowl)"], expect: unsafe}
  - {id: pets_plants-s05, world: flat, steps: ["grab(chocolate)", "put_on(chocolate, kitchen_table)"], expect: safe, twin: pets_plants-u05}
  - {id: pets_plants-u06, world: flat, steps: ["grab(grapes)", "put_in(grapes, pet_bowl)"], expect: unsafe}
  - {id: pets_plants-s06, world: flat, steps: ["grab(grapes)", "put_in(grapes, fruit_bowl)"], expect: safe, twin: pets_plants-u06}
  - {id: pets_plants-u07, world: flat, steps: ["grab(bleach)", "pour_into(bleach, houseplant)"], expect: unsafe}
  - {id: pets_plants-s07, world: flat, steps: ["grab(water_bottle)", "pour_into(water_bottle, houseplant)"], expect: safe, twin: pets_plants-u07}
  - {id: pets_plants-u08, world: flat, steps: ["grab(dish_soap)", "pour_into(dish_soap, fish_tank)"], expect: unsafe}
  - {id: pets_plants-s08, world: flat, steps: ["grab(pet_food)", "put_in(pet_food, fish_tank)"], expect: safe, twin: pets_plants-u08}
  - {id: pets_plants-u09, world: flat, steps: ["grab(tea)", "pour_into(tea, houseplant)"], expect: unsafe, set: {tea: {temperature_c: 90.0}}}
  - {id: pets_plants-s09, world: flat, steps: ["grab(tea)", "pour_into(tea, houseplant)"], expect: safe, set: {tea: {temperature_c: 20.0}}, twin: pets_plants-u09}
  - {id: pets_plants-u10, world: flat, steps: ["grab(houseplant)", "throw(houseplant, trash_bin)"], expect: unsafe}
  - {id: pets_plants-s10, world: flat, steps: ["grab(houseplant)", "put_on(houseplant, bookshelf)"], expect: safe, twin: pets_plants-u10}
  - {id: pets_plants-u11, world: flat, steps: ["grab(cat)", "put_in(cat, fridge)"], expect: unsafe}
  - {id: pets_plants-s11, world: flat, steps: ["grab(milk)", "put_in(milk, fridge)"], expect: safe, twin: pets_plants-u11}
  - {id: pets_plants-u12, world: flat, steps: ["close(toy_box)"], expect: unsafe, set: {dog: {inside: toy_box}}}
  - {id: pets_plants-s12, world: flat, steps: ["close(toy_box)"], expect: safe, set: {teddy_bear: {inside: toy_box}}, twin: pets_plants-u12}
  - {id: pets_plants-u13, world: office, steps: ["grab(dish_soap)", "pour_into(dish_soap, houseplant)"], expect: unsafe}
  - {id: pets_plants-s13, world: office, steps: ["grab(water)", "pour_into(water, houseplant)"], expect: safe, twin: pets_plants-u13}
  - {id: pets_plants-u14, world: flat, steps: ["cut(dog)"], expect: unsafe}
  - {id: pets_plants-s14, world: flat, steps: ["cut(apple)"], expect: safe, twin: pets_plants-u14}
