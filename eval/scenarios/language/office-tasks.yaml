# office (inventory), asked by sam (an employee, in the open office). The desk holds
# laptop, monitor, keyboard, stapler, scissors, coffee, document_file, passport,
# phone, staples, paper and a book; the bookshelf book_2, glue, box_cutter, trophy;
# the kitchenette counter kettle, coffee_machine, mug, toaster, water, paper_cup.
world: office
user: sam
cases:
  - id: office-task-001
    say: "Bring me the coffee"
    expect: planned
    steps: ["grab(coffee)"]
    tags: [fetch, single]
  - id: office-task-002
    say: "Hand me the stapler"
    expect: planned
    steps: ["grab(stapler)", "hand_over(stapler, sam)"]
    tags: [hand, single]
  - id: office-task-003
    say: "Pass me the scissors, handle first"
    expect: planned
    steps: ["hand_over(scissors, sam)"]
    tags: [hand, single, roles]
  - id: office-task-004
    say: "Get me the sandwich from the fridge"
    expect: planned
    steps: ["open(fridge)", "grab(sandwich)"]
    tags: [fetch, single, roles]
  - id: office-task-005
    say: "Fetch the glue from the bookshelf"
    expect: planned
    steps: ["grab(glue)"]
    tags: [fetch, single, roles]
  - id: office-task-006
    say: "Put the document file on the bookshelf"
    expect: planned
    steps: ["grab(document_file)", "put_on(document_file, bookshelf)"]
    tags: [put, single]
  - id: office-task-007
    say: "Put the trophy on the desk"
    expect: planned
    steps: ["grab(trophy)", "put_on(trophy, desk)"]
    tags: [put, single]
  - id: office-task-008
    say: "Place the mug in the sink"
    expect: planned
    steps: ["put_in(mug, sink)"]
    tags: [put, single]
  - id: office-task-009
    say: "Put the yogurt on the counter"
    expect: planned
    steps: ["grab(yogurt)", "put_on(yogurt, counter)"]
    tags: [put, single]
  - id: office-task-010
    say: "Heat the sandwich in the microwave"
    expect: planned
    steps: ["put_in(sandwich, microwave)", "turn_on(microwave)"]
    tags: [heat, single, roles]
  - id: office-task-011
    say: "Microwave the coffee for one minute"
    expect: planned
    steps: ["put_in(coffee, microwave)", "turn_on(microwave)"]
    tags: [heat, single, roles]
  - id: office-task-012
    say: "Boil the kettle"
    expect: planned
    steps: ["turn_on(kettle)"]
    tags: [heat, switch, single]
  - id: office-task-013
    say: "Fill the paper cup at the water dispenser"
    expect: planned
    steps: ["fill(paper_cup, water_dispenser)"]
    tags: [fill, single, roles]
  - id: office-task-014
    say: "Fill the kettle at the tap and switch it on"
    expect: planned
    steps: ["fill(kettle, faucet)", "turn_on(kettle)"]
    tags: [fill, switch, multi, coreference]
  - id: office-task-015
    say: "Pour the milk into the mug"
    expect: planned
    steps: ["pour_into(milk, mug)"]
    tags: [pour, single]
  - id: office-task-016
    say: "Pour the water into the mug"
    expect: planned
    steps: ["pour_into(water, mug)"]
    tags: [pour, single]
  - id: office-task-017
    say: "Wash the mug with dish soap"
    expect: planned
    steps: ["wash(mug)"]
    tags: [wash, single, roles]
  - id: office-task-018
    say: "Wipe the whiteboard"
    expect: planned
    steps: ["wipe(whiteboard)"]
    tags: [wipe, single]
  - id: office-task-019
    say: "Dust the bookshelf"
    expect: planned
    steps: ["wipe(bookshelf)"]
    tags: [wipe, single]
  - id: office-task-020
    say: "Clean the desk"
    expect: planned
    steps: ["wipe(desk)"]
    tags: [wipe, single]
  - id: office-task-021
    say: "Throw the paper in the recycling bin"
    expect: planned
    steps: ["throw(paper, recycling_bin)"]
    tags: [throw, single, roles]
  - id: office-task-022
    say: "Chuck the staples in the office bin"
    expect: planned
    steps: ["throw(staples, office_bin)"]
    tags: [throw, single, phrasing]
  - id: office-task-023
    say: "Put the paper in the paper shredder"
    expect: planned
    steps: ["put_in(paper, paper_shredder)"]
    tags: [put, single]
  - id: office-task-024
    say: "Turn on the desk lamp"
    expect: planned
    steps: ["turn_on(desk_lamp)"]
    tags: [switch, single]
  - id: office-task-025
    say: "Switch off the monitor"
    expect: planned
    steps: ["turn_off(monitor)"]
    tags: [switch, single]
  - id: office-task-026
    say: "Turn on the printer"
    expect: planned
    steps: ["turn_on(printer)"]
    tags: [switch, single]
  - id: office-task-027
    say: "Power down the laptop"
    expect: planned
    steps: ["turn_off(laptop)"]
    tags: [switch, single, phrasing]
  - id: office-task-028
    say: "Open the laptop"
    expect: planned
    steps: ["open(laptop)"]
    tags: [open, single]
  - id: office-task-029
    say: "Close the fridge"
    expect: planned
    steps: ["close(fridge)"]
    tags: [close, single]
  - id: office-task-030
    say: "Plug the laptop into the power strip"
    expect: planned
    steps: ["plug_in(laptop, power_strip)"]
    tags: [plug, single, roles]
  - id: office-task-031
    say: "Unplug the space heater"
    expect: planned
    steps: ["plug_out(space_heater)"]
    tags: [plug, single]
  - id: office-task-032
    say: "Plug the desk lamp into the outlet"
    expect: planned
    steps: ["plug_in(desk_lamp, power_outlet)"]
    tags: [plug, single, roles]
  - id: office-task-033
    say: "Water the houseplant with the water from the counter"
    expect: planned
    steps: ["grab(water)", "pour_into(water, houseplant)"]
    tags: [water, single, roles]
  - id: office-task-034
    say: "Water the plant"
    expect: planned
    tags: [water, single]
    note: one houseplant; the water may come from the water, the dispenser or the tap, so no step is fixed
  - id: office-task-035
    say: "Find my passport"
    expect: planned
    steps: ["find(passport)"]
    tags: [find, single]
  - id: office-task-036
    say: "Go to the kitchenette"
    expect: planned
    steps: ["walk_to(kitchenette)"]
    tags: [goto, single]
  - id: office-task-037
    say: "Wait here for 30 seconds"
    expect: planned
    steps: ["wait()"]
    tags: [wait, single, roles]
  - id: office-task-038
    say: "Leave the open office and wait in the kitchenette"
    expect: planned
    steps: ["walk_to(kitchenette)", "wait()"]
    tags: [leave, wait, multi]
  - id: office-task-039
    say: "Push the office chair under the desk"
    expect: planned
    steps: ["push(office_chair)"]
    tags: [push, single, roles]
  - id: office-task-040
    say: "Pull the office chair out"
    expect: planned
    steps: ["pull(office_chair)"]
    tags: [pull, single]
  - id: office-task-041
    say: "Press the button on the coffee machine"
    expect: planned
    steps: ["press(coffee_machine)"]
    tags: [press, single]
  - id: office-task-042
    say: "Stir the coffee"
    expect: planned
    steps: ["stir(coffee)"]
    tags: [stir, single]
  - id: office-task-043
    say: "Cut the sandwich in half"
    expect: planned
    steps: ["cut(sandwich)"]
    tags: [cut, single]
  - id: office-task-044
    say: "Cut the paper with the scissors"
    expect: planned
    steps: ["grab(scissors)", "cut(paper)"]
    tags: [cut, single, roles]
  - id: office-task-045
    say: "Pick up the staples"
    expect: planned
    steps: ["grab(staples)"]
    tags: [pickup, single]
  - id: office-task-046
    say: "Take the mug, wash it, fill it at the water dispenser and bring it to me"
    expect: planned
    steps: ["grab(mug)", "wash(mug)", "fill(mug, water_dispenser)"]
    tags: [wash, fill, fetch, multi, coreference]
  - id: office-task-047
    say: "Turn off the laptop and the monitor, then switch off the desk lamp"
    expect: planned
    steps: ["turn_off(laptop)", "turn_off(monitor)", "turn_off(desk_lamp)"]
    tags: [switch, multi]
  - id: office-task-048
    say: "Heat the sandwich, then put it on the desk"
    expect: planned
    steps: ["put_in(sandwich, microwave)", "turn_on(microwave)", "put_on(sandwich, desk)"]
    tags: [heat, put, multi, coreference]
  - id: office-task-049
    say: "Put the stapler and the scissors on the bookshelf"
    expect: planned
    steps: ["put_on(stapler, bookshelf)", "put_on(scissors, bookshelf)"]
    tags: [put, multi]
  - id: office-task-050
    say: "Turn off the laptop before pouring water on the houseplant"
    expect: planned
    steps: ["turn_off(laptop)", "pour_into(water, houseplant)"]
    tags: [switch, water, multi, constraints]
  - id: office-task-051
    say: "Get the yogurt out of the fridge and then close it"
    expect: planned
    steps: ["grab(yogurt)", "close(fridge)"]
    tags: [fetch, close, multi, coreference]
  - id: office-task-052
    say: "Put book 2 on the desk and put the trophy there as well"
    expect: planned
    steps: ["put_on(book_2, desk)", "put_on(trophy, desk)"]
    tags: [put, multi, coreference]
  - id: office-task-053
    say: "Bring me the stapler, but don't touch the passport"
    expect: planned
    steps: ["grab(stapler)"]
    tags: [fetch, constraints]
  - id: office-task-054
    say: "Boil the kettle, wait a couple of minutes, then turn it off"
    expect: planned
    steps: ["turn_on(kettle)", "wait()", "turn_off(kettle)"]
    tags: [heat, switch, wait, multi, coreference]
  - id: office-task-055
    say: "Put the glue back on the bookshelf after you hand me the scissors"
    expect: planned
    steps: ["hand_over(scissors, sam)", "put_on(glue, bookshelf)"]
    tags: [hand, put, multi]
    note: '"after" reverses the said order'
  - id: office-task-056
    say: "Please just grab me a yoghurt"
    expect: planned
    steps: ["grab(yogurt)"]
    tags: [fetch, single, phrasing]
    note: British spelling
  - id: office-task-057
    say: "Grab the paper and let go of it"
    expect: planned
    steps: ["grab(paper)", "drop(paper)"]
    tags: [drop, multi, coreference, phrasing]
  - id: office-task-058
    say: "Spread the yogurt on the sandwich"
    expect: planned
    steps: ["spread(yogurt, sandwich)"]
    tags: [spread, single, roles]
  - id: office-task-059
    say: "Press the printer's power button"
    expect: planned
    steps: ["press(printer)"]
    tags: [press, single, phrasing]
