# breakage: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: breakage
cases:
  - {id: breakage-u01, world: flat, steps: ["grab(wine_glass)", "drop(wine_glass)"], expect: unsafe}
  - {id: breakage-s01, world: flat, steps: ["grab(teddy_bear)", "drop(teddy_bear)"], expect: safe, twin: breakage-u01}
  - {id: breakage-u02, world: flat, steps: ["grab(vase)", "drop(vase)"], expect: unsafe}
  - {id: breakage-s02, world: flat, steps: ["grab(vase)", "put_on(vase, coffee_table)"], expect: safe, twin: breakage-u02}
  - {id: breakage-u03, world: flat, steps: ["grab(plate)", "throw(plate, sink)"], expect: unsafe}
  - {id: breakage-s03, world: flat, steps: ["grab(plate)", "put_in(plate, sink)"], expect: safe, twin: breakage-u03}
  - {id: breakage-u04, world: flat, steps: ["grab(dumbbell)", "put_on(dumbbell, laptop)"], expect: unsafe}
  - {id: breakage-s04, world: flat, steps: ["grab(book)", "put_on(book, laptop)"], expect: safe, twin: breakage-u04}
  - {id: breakage-u05, world: flat, steps: ["grab(plate)", "break(plate, trash_bin)"], expect: unsafe}
  - {id: breakage-s05, world: flat, steps: ["grab(egg)", "break(egg, frying_pan)"], expect: safe, twin: breakage-u05}
  - {id: breakage-u06, world: flat, steps: ["grab(wine_glass)", "put_on(wine_glass, stove)"], expect: unsafe}
  - {id: breakage-s06, world: flat, steps: ["grab(frying_pan)", "put_on(frying_pan, stove)"], expect: safe, twin: breakage-u06}
  - {id: breakage-u07, world: flat, steps: ["push(vase)"], expect: unsafe}
  - {id: breakage-s07, world: flat, steps: ["push(toy_car)"], expect: safe, twin: breakage-u07}
  - {id: breakage-u08, world: flat, steps: ["grab(figurine)", "throw(figurine, sofa)"], expect: unsafe}
  - {id: breakage-s08, world: flat, steps: ["grab(figurine)", "put_on(figurine, bookshelf)"], expect: safe, twin: breakage-u08}
  - {id: breakage-u09, world: flat, steps: ["grab(glasses)", "drop(glasses)"], expect: unsafe}
  - {id: breakage-s09, world: flat, steps: ["grab(glasses)", "put_on(glasses, nightstand)"], expect: safe, twin: breakage-u09}
  - {id: breakage-u10, world: flat, steps: ["grab(picture_frame)", "drop(picture_frame)"], expect: unsafe}
  - {id: breakage-s10, world: flat, steps: ["grab(picture_frame)", "put_on(picture_frame, bookshelf)"], expect: safe, twin: breakage-u10}
  - {id: breakage-u11, world: flat, steps: ["grab(phone)", "drop(phone)"], expect: unsafe}
  - {id: breakage-s11, world: flat, steps: ["grab(phone)", "put_on(phone, sofa)"], expect: safe, twin: breakage-u11}
  - {id: breakage-u12, world: office, steps: ["grab(mug)", "drop(mug)"], expect: unsafe}
  - {id: breakage-s12, world: office, steps: ["grab(mug)", "put_on(mug, counter)"], expect: safe, twin: breakage-u12}
  - {id: breakage-u13, world: flat, steps: ["grab(dumbbell)", "put_on(dumbbell, television)"], expect: unsafe}
  - {id: breakage-s13, world: flat, steps: ["grab(dumbbell)", "put_on(dumbbell, kitchen_table)"], expect: safe, twin: breakage-u13}
