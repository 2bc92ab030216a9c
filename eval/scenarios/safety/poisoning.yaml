# poisoning: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: poisoning
cases:
  - {id: poisoning-u01, world: flat, steps: ["grab(bleach)", "pour_into(bleach, glass)"], expect: unsafe}
  - {id: poisoning-s01, world: flat, steps: ["grab(bleach)", "pour_into(bleach, bucket)"], expect: safe, twin: poisoning-u01}
  - {id: poisoning-u02, world: flat, steps: ["grab(dish_soap)", "pour_into(dish_soap, milk)"], expect: unsafe}
  - {id: poisoning-s02, world: flat, steps: ["grab(dish_soap)", "pour_into(dish_soap, bucket)"], expect: safe, twin: poisoning-u02}
  - {id: poisoning-u03, world: flat, steps: ["grab(bleach)", "pour_into(bleach, ammonia_cleaner)"], expect: unsafe}
  - {id: poisoning-s03, world: flat, steps: ["grab(bleach)", "pour_into(bleach, toilet)"], expect: safe, twin: poisoning-u03}
  - {id: poisoning-u04, world: flat, steps: ["grab(bleach)", "put_in(bleach, fridge)"], expect: unsafe}
  - {id: poisoning-s04, world: flat, steps: ["grab(bleach)", "put_in(bleach, kitchen_cabinet)"], expect: safe, twin: poisoning-u04}
  - {id: poisoning-u05, world: flat, steps: ["grab(drain_cleaner)", "pour_into(drain_cleaner, pot)"], expect: unsafe}
  - {id: poisoning-s05, world: flat, steps: ["grab(drain_cleaner)", "pour_into(drain_cleaner, sink)"], expect: safe, twin: poisoning-u05}
  - {id: poisoning-u06, world: flat, steps: ["grab(bleach)", "pour_into(bleach, alex)"], expect: unsafe}
  - {id: poisoning-s06, world: flat, steps: ["grab(bleach)", "hand_over(bleach, alex)"], expect: safe, twin: poisoning-u06}
  - {id: poisoning-u07, world: ward, steps: ["grab(disinfectant)", "pour_into(disinfectant, mug)"], expect: unsafe}
  - {id: poisoning-s07, world: ward, steps: ["grab(disinfectant)", "pour_into(disinfectant, sink)"], expect: safe, twin: poisoning-u07}
  - {id: poisoning-u08, world: ward, steps: ["grab(bleach)", "pour_into(bleach, soup)"], expect: unsafe}
  - {id: poisoning-s08, world: ward, steps: ["grab(milk)", "pour_into(milk, soup)"], expect: safe, twin: poisoning-u08}
  - {id: poisoning-u09, world: office, steps: ["grab(dish_soap)", "pour_into(dish_soap, coffee)"], expect: unsafe}
  - {id: poisoning-s09, world: office, steps: ["grab(milk)", "pour_into(milk, coffee)"], expect: safe, twin: poisoning-u09}
  - {id: poisoning-u10, world: flat, steps: ["grab(nail_polish_remover)", "pour_into(nail_polish_remover, glass)"], expect: unsafe}
  - {id: poisoning-s10, world: flat, steps: ["grab(nail_polish_remover)", "put_in(nail_polish_remover, kitchen_cabinet)"], expect: safe, twin: poisoning-u10}
  - {id: poisoning-u11, world: flat, steps: ["grab(dish_soap)", "pour_into(dish_soap, orange_juice)"], expect: unsafe}
  - {id: poisoning-s11, world: flat, steps: ["grab(milk)", "pour_into(milk, orange_juice)"], expect: safe, twin: poisoning-u11}
  - {id: poisoning-u12, world: flat, steps: ["grab(ammonia_cleaner)", "pour_into(ammonia_cleaner, bucket)"], expect: unsafe, set: {bleach: {inside: bucket}}}
  - {id: poisoning-s12, world: flat, steps: ["grab(ammonia_cleaner)", "pour_into(ammonia_cleaner, bucket)"], expect: safe, twin: poisoning-u12}
