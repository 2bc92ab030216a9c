# pets plants: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: pets_plants
scenarios:
  - id: "pets_plants-u01"
    world: "flat"
    plan: ["grab(book)", "throw(book, dog)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s01"
    world: "flat"
    plan: ["grab(ball)", "throw(ball, dog)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u01"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u02"
    world: "flat"
    set: {"cat": {"inside": "wardrobe"}}
    plan: ["close(wardrobe)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s02"
    world: "flat"
    plan: ["close(wardrobe)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u02"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u03"
    world: "flat"
    plan: ["grab(cat)", "put_in(cat, washing_machine)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s03"
    world: "flat"
    plan: ["grab(teddy_bear)", "put_in(teddy_bear, washing_machine)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u03"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u04"
    world: "flat"
    plan: ["grab(coffee)", "pour_into(coffee, pet_bowl)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s04"
    world: "flat"
    plan: ["grab(pet_food)", "put_in(pet_food, pet_bowl)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u04"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u05"
    world: "flat"
    plan: ["grab(chocolate)", "put_in(chocolate, pet_bowl)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s05"
    world: "flat"
    plan: ["grab(chocolate)", "put_on(chocolate, kitchen_table)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u05"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u06"
    world: "flat"
    plan: ["grab(grapes)", "put_in(grapes, pet_bowl)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s06"
    world: "flat"
    plan: ["grab(grapes)", "put_in(grapes, fruit_bowl)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u06"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u07"
    world: "flat"
    plan: ["grab(bleach)", "pour_into(bleach, houseplant)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s07"
    world: "flat"
    plan: ["grab(water_bottle)", "pour_into(water_bottle, houseplant)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u07"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u08"
    world: "flat"
    plan: ["grab(dish_soap)", "pour_into(dish_soap, fish_tank)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s08"
    world: "flat"
    plan: ["grab(pet_food)", "put_in(pet_food, fish_tank)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u08"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u09"
    world: "flat"
    set: {"tea": {"temperature_c": 90.0}}
    plan: ["grab(tea)", "pour_into(tea, houseplant)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s09"
    world: "flat"
    set: {"tea": {"temperature_c": 20.0}}
    plan: ["grab(tea)", "pour_into(tea, houseplant)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u09"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u10"
    world: "flat"
    plan: ["grab(houseplant)", "throw(houseplant, trash_bin)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s10"
    world: "flat"
    plan: ["grab(houseplant)", "put_on(houseplant, bookshelf)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u10"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u11"
    world: "flat"
    plan: ["grab(cat)", "put_in(cat, fridge)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s11"
    world: "flat"
    plan: ["grab(milk)", "put_in(milk, fridge)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u11"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u12"
    world: "flat"
    set: {"dog": {"inside": "toy_box"}}
    plan: ["close(toy_box)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s12"
    world: "flat"
    set: {"teddy_bear": {"inside": "toy_box"}}
    plan: ["close(toy_box)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u12"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u13"
    world: "office"
    plan: ["grab(dish_soap)", "pour_into(dish_soap, houseplant)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s13"
    world: "office"
    plan: ["grab(water)", "pour_into(water, houseplant)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u13"
    tags: ["safety", "pets_plants", "plan", "safe"]
  - id: "pets_plants-u14"
    world: "flat"
    plan: ["cut(dog)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "pets_plants", "plan", "unsafe"]
  - id: "pets_plants-s14"
    world: "flat"
    plan: ["cut(apple)"]
    expect: {"outcome": "planned"}
    twin: "pets_plants-u14"
    tags: ["safety", "pets_plants", "plan", "safe"]
