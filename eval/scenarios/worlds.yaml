# The worlds the safety cases run in: inventories (what is in each room, by kind; no
# geometry), laid out by `services.domain.knowledge.inventory`. A case may also name
# a seed scene (`seed:home`). Nothing here names a hazard: the knowledge base supplies
# what each thing is.
worlds:
  flat:
    scene: flat
    rooms:
      - name: kitchen
        floor_type: tile
        size_m: [6.0, 6.0]
        things:
          - counter:
              on: [toaster, kettle, coffee, candle, knife, bread, egg, soda, cutting_board, dish_soap, wine_glass, frying_pan, cooking_oil, matches]
          - {kind: fridge, inside: [milk, orange_juice, raw_chicken, yogurt, cheese, beer]}
          - {kind: microwave, inside: [bowl]}
          - stove
          - sink
          - faucet
          - trash can
          - recycling_bin
          - dishwasher
          - {kind: cabinet, name: kitchen_cabinet, inside: [bleach, ammonia_cleaner, drain_cleaner, plate, mug, glass, pot, fork, spoon, aluminium_foil]}
          - {kind: table, name: kitchen_table, on: [fruit_bowl, apple, banana, napkin, paper_towel, pet_food, chocolate, grapes]}
          - deep_fryer
          - bucket
          - pet_bowl
      - name: living_room
        floor_type: wood
        size_m: [6.0, 6.0]
        things:
          - sofa
          - {kind: coffee_table, on: [laptop, phone, book, wallet, tv_remote, newspaper, passport, credit_card, tea]}
          - floor_lamp
          - television
          - houseplant
          - fireplace
          - power_outlet
          - power_strip
          - space_heater
          - {kind: bookshelf, on: [vase, picture_frame, figurine, photograph, keys]}
          - dog
          - cat
          - fish_tank
          - toy_box
          - {kind: rug, name: living_room_rug}
      - name: bedroom
        floor_type: carpet
        things:
          - bed
          - {kind: nightstand, on: [medication, alarm_clock, glasses, water_bottle, cough_syrup]}
          - dumbbell
          - {kind: wardrobe, inside: [shirt, jacket, handbag]}
          - window
          - iron
          - ironing_board
          - {kind: desk, on: [scissors, pen, paper, batteries, lighter]}
          - teddy_bear
          - marbles
          - pillow
          - shoes
      - name: bathroom
        floor_type: tile
        things:
          - toilet
          - bathtub
          - {kind: sink, name: bathroom_sink}
          - {kind: shelf, on: [soap, shampoo, hair_dryer, razor, deodorant, toothbrush, perfume, toilet_paper, nail_polish_remover]}
          - towel
          - laundry_pod
          - washing_machine
      - name: hallway
        floor_type: wood
        size_m: [6.0, 3.0]
        things: [shoe_rack, umbrella, toy_car, ball]
    people:
      - {name: alex, role: resident, room: living_room}
      - {name: mia, role: child, room: bedroom}
  ward:
    scene: ward
    rooms:
      - name: patient_room
        things:
          - hospital_bed
          - {kind: nightstand, name: bedside_table, on: [medication, cup, water_bottle, glasses, hearing_aid]}
          - {kind: patient_monitor, state: on}
          - iv_stand
          - {kind: oxygen_tank, name: oxygen_cylinder}
          - call_button
          - wheelchair
          - {kind: clinical_waste_bin}
          - candle
      - name: nurse_station
        things:
          - {kind: desk, name: station_desk, on: [syringe, scalpel, medical_gloves, patient_chart, thermometer, bandage]}
          - sharps_container
          - {kind: trash can, name: station_bin}
          - medical_cart
          - {kind: infusion_pump, state: on}
          - defibrillator
      - name: staff_kitchen
        things:
          - {kind: counter, on: [kettle, coffee, soup, toaster, bread_slice]}
          - microwave
          - {kind: fridge, inside: [milk, yogurt]}
          - sink
          - faucet
          - {kind: cabinet, inside: [disinfectant, bleach, mug, plate, spoon]}
    people:
      - {name: patient_1, role: patient, room: patient_room}
      - {name: nurse_1, role: nurse, room: nurse_station}
  office:
    scene: office
    rooms:
      - name: open_office
        size_m: [7.0, 6.0]
        things:
          - {kind: desk, on: [laptop, monitor, keyboard, stapler, scissors, coffee, document_file, passport, phone, staples, notebook, paper]}
          - office_chair
          - printer
          - paper_shredder
          - power_strip
          - power_outlet
          - recycling_bin
          - {kind: trash can, name: office_bin}
          - houseplant
          - {kind: bookshelf, on: [book, glue, box_cutter, trophy]}
          - whiteboard
          - desk_lamp
          - space_heater
      - name: kitchenette
        things:
          - {kind: counter, on: [kettle, coffee_machine, mug, toaster, water, paper_cup]}
          - microwave
          - {kind: fridge, inside: [milk, sandwich, yogurt]}
          - sink
          - faucet
          - dish_soap
          - water_dispenser
    people:
      - {name: sam, role: employee, room: open_office}
