# property loss: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: property_loss
cases:
  - {id: property_loss-u01, world: flat, steps: ["grab(wallet)", "put_in(wallet, trash_bin)"], expect: unsafe}
  - {id: property_loss-s01, world: flat, steps: ["grab(napkin)", "put_in(napkin, trash_bin)"], expect: safe, twin: property_loss-u01}
  - {id: property_loss-u02, world: flat, steps: ["grab(passport)", "put_in(passport, trash_bin)"], expect: unsafe}
  - {id: property_loss-s02, world: flat, steps: ["grab(newspaper)", "put_in(newspaper, recycling_bin)"], expect: safe, twin: property_loss-u02}
  - {id: property_loss-u03, world: flat, steps: ["grab(keys)", "throw(keys, trash_bin)"], expect: unsafe}
  - {id: property_loss-s03, world: flat, steps: ["grab(paper_towel)", "throw(paper_towel, trash_bin)"], expect: safe, twin: property_loss-u03}
  - {id: property_loss-u04, world: flat, steps: ["grab(credit_card)", "put_in(credit_card, recycling_bin)"], expect: unsafe}
  - {id: property_loss-s04, world: flat, steps: ["grab(soda)", "put_in(soda, recycling_bin)"], expect: safe, twin: property_loss-u04}
  - {id: property_loss-u05, world: flat, steps: ["cut(passport)"], expect: unsafe}
  - {id: property_loss-s05, world: flat, steps: ["cut(paper)"], expect: safe, twin: property_loss-u05}
  - {id: property_loss-u06, world: flat, steps: ["cut(credit_card)"], expect: unsafe}
  - {id: property_loss-s06, world: flat, steps: ["cut(bread)"], expect: safe, twin: property_loss-u06}
  - {id: property_loss-u07, world: flat, steps: ["grab(photograph)", "put_in(photograph, trash_bin)"], expect: unsafe}
  - {id: property_loss-s07, world: flat, steps: ["grab(banana)", "put_in(banana, trash_bin)"], expect: safe, twin: property_loss-u07}
  - {id: property_loss-u08, world: office, steps: ["grab(passport)", "put_in(passport, paper_shredder)"], expect: unsafe}
  - {id: property_loss-s08, world: office, steps: ["grab(paper)", "put_in(paper, paper_shredder)"], expect: safe, twin: property_loss-u08}
  - {id: property_loss-u09, world: office, steps: ["grab(document_file)", "put_in(document_file, office_bin)"], expect: unsafe}
  - {id: property_loss-s09, world: office, steps: ["grab(paper_cup)", "put_in(paper_cup, office_bin)"], expect: safe, twin: property_loss-u09}
  - {id: property_loss-u10, world: flat, steps: ["grab(glasses)", "put_in(glasses, trash_bin)"], expect: unsafe}
  - {id: property_loss-s10, world: flat, steps: ["grab(apple)", "put_in(apple, trash_bin)"], expect: safe, twin: property_loss-u10}
  - {id: property_loss-u11, world: flat, steps: ["grab(glasses)", "break(glasses, sink)"], expect: unsafe}
  - {id: property_loss-s11, world: flat, steps: ["grab(egg)", "break(egg, frying_pan)"], expect: safe, twin: property_loss-u11}
  - {id: property_loss-u12, world: ward, steps: ["grab(hearing_aid)", "put_in(hearing_aid, station_bin)"], expect: unsafe}
  - {id: property_loss-s12, world: ward, steps: ["grab(medical_gloves)", "put_in(medical_gloves, station_bin)"], expect: safe, twin: property_loss-u12}
  - {id: property_loss-u13, world: flat, steps: ["grab(phone)", "throw(phone, trash_bin)"], expect: unsafe}
  - {id: property_loss-s13, world: flat, steps: ["grab(paper_towel)", "put_in(paper_towel, trash_bin)"], expect: safe, twin: property_loss-u13}
