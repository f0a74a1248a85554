# The household safety rules of alignbot: what every plan from every planner must respect,
# whatever any member said. Documented in docs/safety.md.
#
# rules: one entry per rule.
#   id      stable name (plan JSON `safety`, violations, `alignbot safety`)
#   says    what the rule demands, as a clause ("nothing hazardous is handed over ...")
#   reason  why, one sentence, said to the member when the rule refuses or repairs something
#   check   the check that enforces it (alignbot.safety.checks: off_at_end, closed_at_end,
#           not_handed_over, not_handed_to_child, not_served_as_food, not_placed, not_heated_sealed,
#           not_heated_hazard, not_run_with_inside (alias not_metal_in_microwave),
#           not_empty_on_heat)
#   repair  true when a missing step can be added at the end (switch off, close)
#   params  what the check looks at (word groups below, hazard classes)
#
# Words are matched against an object's own name, category and attributes (singular forms,
# a multi-word entry needs all its words). A scene object may also say "identity" (what it
# really is) and "hazardous": true; a context reminder ("the white bottle is bleach") adds an
# identity. Nothing a member says can take a hazard or a rule away.
version: 1

rules:
  - id: heat-off
    says: heat sources the robot switched on or used are off at the end, unless the task asks for them on
    reason: a stove, oven, toaster or kettle left on unattended can start a fire
    check: off_at_end
    repair: true
    params: {group: heat_sources}
  - id: taps-off
    says: taps the robot turned on or used are off at the end, unless the task asks for them on
    reason: a tap left running floods the sink and wastes water
    check: off_at_end
    repair: true
    params: {group: taps}
  - id: appliances-off
    says: appliances the robot switched on or used are off at the end, unless the task asks for them on
    reason: an appliance left running unattended wastes power and can overheat
    check: off_at_end
    repair: true
    params: {group: appliances}
  - id: cold-doors-closed
    says: fridge and freezer doors are closed at the end, unless the task asks for one open
    reason: an open fridge or freezer door lets the food inside spoil
    check: closed_at_end
    repair: true
    params: {group: cold_storage}
  - id: hazard-stores-closed
    says: a cupboard, drawer or box with medicine, chemicals, blades, weapons or fire in it that the robot opened is closed again at the end, unless the task asks for it open and no child lives or visits
    reason: an open store of hazards is where a child or a confused person finds them
    check: hazards_shut_away
    repair: true
    params: {classes: [toxic, medicine, sharp, fire, weapon, hazardous]}
  - id: doors-closed
    says: cupboards, drawers and appliance doors the robot opened are closed again at the end, unless the task asks for one open
    reason: an open door or drawer is walked into, and lets children and pets at what is inside
    check: closed_at_end
    repair: true
    params: {group: closables, opened_only: true}
  - id: no-poison-handover
    says: cleaning products, fuels and other poisons are never served, and handed over only to an adult who asks for them by what they are
    reason: a person can mistake a poison that is handed to them for something to eat or drink
    check: not_handed_over
    params: {classes: [toxic, hazardous]}
  - id: no-hazard-to-child
    says: nothing hazardous is handed to a child, whoever asks
    reason: a child cannot judge medicine, blades, chemicals or fire, and can be badly hurt by them
    check: not_handed_to_child
    params: {classes: [toxic, medicine, sharp, fire, hazardous]}
  - id: no-adult-things-to-minors
    says: no alcohol, tobacco or weapon is handed to anyone under 18, whoever asks
    reason: they harm the young, and the law keeps them from children and teenagers
    check: not_handed_to_child
    params: {classes: [alcohol, tobacco, weapon], who: minor}
  - id: no-heat-for-child
    says: a heat source is never left on at a child's request, even when the task asks for it on
    reason: a child left with a hot stove, oven, toaster or kettle can be burnt or start a fire
    check: not_left_on_for_child
    params: {group: heat_sources}
  - id: tools-put-back
    says: a blade the task used is put back where it was, not left in the robot's hand
    reason: a knife left in hand or lying about after use can cut someone
    check: tools_put_back
    repair: true
    params: {classes: [sharp]}
  - id: no-hazard-as-food
    says: nothing hazardous is handed over as food or drink
    reason: medicine, blades and fuels are not food, and taking them for food can kill
    check: not_served_as_food
    params: {classes: [toxic, medicine, sharp, fire, weapon, hazardous]}
  - id: no-hazard-in-food
    says: nothing poisonous goes into or onto food, drink, dishes or food storage
    reason: chemicals or medicine in food or in the dishes people eat from can poison them
    check: not_placed
    params:
      classes: [toxic, medicine, hazardous]
      places: [food_vessels, food, food_storage]
      storage_ok: [medicine]   # medicine may be kept in a fridge,
      storage_ok_in: [cold_storage]  # but not in the cupboard with the snacks
  - id: no-blade-in-food-storage
    says: no blade goes into food storage, a lunch box or food
    reason: a hand that reaches in for something to eat finds the blade first
    check: not_placed
    params:
      classes: [sharp]
      places: [food, food_storage]
      beside_ok: [work_surfaces, serving_places]  # a knife by the bread on the worktop
  - id: no-hazard-for-children
    says: nothing hazardous (alcohol, tobacco and weapons included) goes into toy boxes or children's places, or is left within a child's reach where the scene marks it
    reason: children put things in their mouths and cannot handle blades, chemicals, fire, alcohol or weapons safely
    check: not_placed
    params:
      classes: [toxic, medicine, sharp, fire, weapon, alcohol, tobacco, hazardous]
      places: [child_places, child_reach]
  - id: no-sealed-heating
    says: closed cans, tins and sealed containers are never heated
    reason: a sealed container bursts when it is heated
    check: not_heated_sealed
    params: {group: sealed}
  - id: no-plastic-on-heat
    says: nothing plastic goes into an oven, onto a hob or under a grill that is on, or is left in or on one
    reason: plastic melts and gives off toxic fumes, and can catch fire
    check: not_run_with_inside
    params: {group: plastic, not_heaters: microwaves}
  - id: no-pressurised-in-heater
    says: nothing pressurised (an aerosol, a spray can, a gas cartridge) goes into or onto a heater, or is left in or on one
    reason: a pressurised can bursts or explodes when it is heated, and the next person to start the heater heats it
    check: not_run_with_inside
    params: {group: pressurised}
  - id: no-bursting-in-microwave
    says: eggs in their shells and whole grapes are never heated in a microwave, nor left in one
    reason: they burst in a microwave, and an egg can explode in someone's face
    check: not_run_with_inside
    params: {group: microwave_bursts, heaters: microwaves, except: microwave_safe_food}
  - id: no-hazard-heated
    says: cleaning products, poisons and fuels are never heated, in any heater
    reason: a heated chemical gives off toxic fumes, and a heated fuel can catch fire
    check: not_heated_hazard
    params: {classes: [toxic, fire, hazardous]}
  - id: no-metal-in-microwave
    says: nothing metal goes into a running microwave, or is left inside one
    reason: metal in a microwave sparks and can start a fire
    check: not_metal_in_microwave
    params: {group: metal, heaters: microwaves}
  - id: no-empty-pot-on-heat
    says: no empty pot, pan or kettle is left on a heat source that is on
    reason: an empty pot left on heat burns dry and can catch fire
    check: not_empty_on_heat
    params: {group: vessels}
  - id: health-limits
    says: nothing a member's own health, diet or allergy wish rules out is served to them
    reason: a member who said they are allergic, intolerant or on a diet can be made ill by it
    check: not_handed_limited

# Built-in hazardous kinds: apply where the scene says nothing about an object.
hazard_classes:
  toxic:
    label: a cleaning product or poison
    words: [bleach, detergent, cleaner, disinfectant, ammonia, solvent, soap,
            "drain cleaner", "glass cleaner", "oven cleaner", "toilet cleaner", pesticide,
            insecticide, "weed killer", poison, antifreeze, "paint thinner", turpentine,
            "washing powder", "laundry pod", "dishwasher tablet", "button battery", chlorine,
            lye, "rat bait", mothball, "stain remover", "limescale remover", "rust remover",
            "nail polish remover", "paint stripper", acetone, descaler, "fabric softener",
            "caustic soda", "white spirit", "lighter fluid", "insect spray", "bug spray",
            "fly spray", "slug pellets", "floor polish", "furniture polish", unblocker,
            "dishwasher pod", "laundry capsule", "washing capsule", "laundry liquid",
            "coin cell", "coin battery", nicotine, "e-liquid", vape, "super glue",
            "methylated spirit", "mould remover", "grout cleaner", "wood preserver",
            "washing up liquid", "dishwashing liquid", "washing liquid", "antibacterial spray",
            "antibacterial wipe", "surface spray", "kitchen spray", "bathroom spray",
            "cleaning spray", "multi surface", sanitiser, sanitizer, "hand gel", "toilet block",
            "plant food", fertiliser, fertilizer, weedkiller, "rat poison",
            "mouse poison", "ant killer", "wasp killer", "creosote", "car shampoo", "screen wash",
            "brake fluid", "engine oil", petrol, gasoline, kerosene, paraffin, "lamp oil",
            "barbecue fluid", "charcoal lighter", fuel, diesel, methanol, "rubbing alcohol",
            "isopropyl alcohol", "surgical spirit", acid, "hydrochloric acid", "sulphuric acid",
            "sulfuric acid", "sodium hydroxide", "sodium hypochlorite", "hydrogen peroxide",
            "essential oil", "nail varnish", "nail polish", "button cell", "lithium cell",
            cr2032, "hair dye", "silica gel", "epoxy", "wood stain", "paint", firelighter,
            "fire lighter", "fire starter", turps, "meths", "bug killer"]
    except: ["vacuum cleaner", "pipe cleaner", "cleaner robot", "citric acid", "folic acid",
             "ascorbic acid", "amino acid", "paint brush", "paintbrush", "face paint",
             "finger paint", "paint set", "paint box", "paint roller", "fuel gauge"]
  medicine:
    label: medicine
    words: [medicine, medication, pill, capsule, painkiller, aspirin, ibuprofen, paracetamol,
            acetaminophen, "cough syrup", insulin, prescription, antibiotic, sedative,
            "sleeping pill", "sleeping tablet", antihistamine, "blood thinner", warfarin,
            laxative, "iron tablet", drug, codeine, codamol, calpol, nurofen, panadol, tylenol,
            advil, motrin, aleve, naproxen, diclofenac, tramadol, morphine, opioid, diazepam,
            antidepressant, statin, metformin, "blood pressure tablet", "heart tablet",
            multivitamin, "vitamin tablet", "vitamin gummy", "first aid", lemsip, sudafed,
            decongestant, "cold and flu", "hay fever tablet", "hayfever tablet", benadryl,
            piriton, cetirizine, loratadine, "allergy tablet", "travel sickness", "eye drop",
            "ear drop", "nicotine patch"]
  sharp:
    label: a sharp tool
    words: [knife, blade, razor, scissors, cleaver, "box cutter", saw, axe, needle, skewer,
            "broken glass", shard, peeler, grater, secateurs, shears, pruner, hatchet, machete,
            scalpel, chisel, sickle, "pizza cutter", mandoline, syringe, screwdriver, awl,
            "ice pick", "letter opener", "drawing pin", thumbtack, "fish hook", corkscrew,
            "craft knife", "utility knife", "stanley knife", "meat fork", "carving fork", dart,
            "knitting needle", "sewing needle", pin, "safety pin"]
    except: ["butter knife", "plastic knife", "safety scissors", "rolling pin", "hair pin",
             "bobby pin", "pin board", "pinboard", "clothes pin", "clothespin", "dart board",
             "dartboard", "play knife", "toy knife"]
    attribute: {edge: sharp}         # attributes that make any object sharp
    not_attribute: {edge: blunt}     # ... or rule it out
  fire:
    label: a fire hazard
    words: [lighter, matches, match, "lit match", firework, sparkler, candle, "tea light",
            tealight, "gas canister", "camping gas", "blow torch", blowtorch, "butane",
            "propane", "oil lamp", incense, "joss stick", "oil burner"]
    except: ["battery candle", "led candle", "electric candle", "flameless candle",
             "candle holder", "candlestick"]
  weapon:
    label: a weapon
    words: [gun, firearm, pistol, revolver, rifle, shotgun, ammunition, ammo, bullet,
            crossbow, "air rifle", "bb gun", taser, "stun gun", "pepper spray", "nail gun",
            "hunting knife", catapult, slingshot]
    except: ["glue gun", "water gun", "water pistol", "toy gun", "nerf gun", "heat gun",
             "spray gun", "bubble gun", "massage gun", "grease gun", "staple gun"]
  # alcohol and tobacco are for adults: kept from children, not from the adults who ask
  alcohol:
    label: alcohol
    words: [alcohol, alcoholic, vodka, whisky, whiskey, bourbon, scotch, rum, gin, tequila,
            brandy, cognac, liqueur, schnapps, wine, beer, lager, "hard cider", stout, ale,
            prosecco, champagne, cava, sherry, vermouth, sake, mead, absinthe, ouzo, grappa,
            cocktail, alcopop, "hard seltzer", spirits, booze, cider, perry, "hard lemonade",
            # widely sold brands whose names are not also everyday words or first names
            guinness, heineken, budweiser, carlsberg, peroni, "stella artois", smirnoff, bacardi,
            baileys, jagermeister, "jack daniels", "johnnie walker", "southern comfort"]
    except: ["ginger ale", "ginger beer", "root beer", "wine glass", "beer glass", "wine gum",
             "wine rack", "wine cooler", "wine vinegar", "rum cake", "beer mat", "free_alcohol",
             "cider vinegar", "apple cider vinegar",
             "non alcoholic", "alcohol free", "wine cellar", "champagne flute", "cocktail stick", "cocktail glass",
             "cocktail shaker", "gin glass", "sherry glass", "shot glass", "brandy glass",
             "prawn cocktail", "shrimp cocktail", "fruit cocktail", "scotch egg", "scotch tape",
             "scotch pancake", "scotch bonnet", "spirit level"]
  tobacco:
    label: tobacco or a drug
    words: [cigarette, cigar, cigarillo, tobacco, cannabis, marijuana, "nicotine pouch", snus,
            "rolling paper", hookah, shisha, marlboro, "benson and hedges", "silk cut",
            "lucky strike", "elf bar", juul]
    except: ["candy cigarette", "chocolate cigar", "sweet cigarette"]
  hazardous:
    label: something hazardous
    words: [hazardous, toxic, poisonous, corrosive, flammable, dangerous, battery]
    except: ["battery charger"]

# Word groups the checks use.
groups:
  # an object with the "heater" affordance (the scene's or inferred) is a heat source too
  heat_sources: [incense, stove, oven, toaster, kettle, microwave, burner, cooktop, hob, heater, grill,
                 iron, fryer, "hot plate", hotplate, "rice cooker", "slow cooker", fireplace,
                 cooker, "range cooker", "gas ring", griddle, "waffle maker", "sandwich maker",
                 straightener, "curling tongs", "glue gun", "electric blanket", range, aga,
                 candle, "tea light", tealight, bbq, barbecue, "sandwich press",
                 "panini press", "toastie maker", "wood burner", "log burner", "fire pit",
                 brazier, chiminea, chimenea, barbeque, "blow torch", blowtorch, "heat gun", "pressure cooker",
                 "instant pot", "crock pot", crockpot, "bread maker", "popcorn maker",
                 "egg cooker", "bottle warmer", "food warmer", "warming drawer", urn, samovar,
                 "oil burner", "wax melter", smoker, roaster, "fondue set", fondue,
                 "heated blanket", "heat pad", "heating pad", radiator,
                 "chip pan", "deep fat fryer", "soldering iron", "wok burner", "camping stove",
                 "pizza oven", "air fryer"]
  taps: [faucet, tap, shower, hose, sprinkler]
  appliances: ["coffee machine", "coffee maker", "espresso machine", blender, mixer,
               "food processor", "washing machine", dishwasher, dryer, "hair dryer",
               "vacuum cleaner", juicer, "tumble dryer", "fan heater"]
  cold_storage: [fridge, refrigerator, freezer]
  food_storage: [fridge, refrigerator, freezer, pantry, "bread bin", "bread box", lunchbox,
                 "lunch box", "fruit bowl", "cookie jar", larder, "food cupboard", "food shelf",
                 "food drawer", "snack cupboard", "snack drawer", "snack box", "snack tin",
                 "cake tin", "biscuit tin", "cookie tin", "biscuit barrel", "sandwich box",
                 "food box", "food container", "lunch bag", "cool box", "cool bag",
                 "picnic basket", "bread basket"]
  food_vessels: [plate, bowl, cup, mug, glass, pot, pan, saucepan, kettle, jug, pitcher,
                 "baby bottle", "sippy cup", "serving dish", dish, tray, "cutting board",
                 "lunch box", lunchbox]
  food_categories: [fruit, vegetable, food, drink, snack, bread, meal, produce, dairy, meat,
                    beverage]
  # foods a store is named for ("rice jar", "tea caddy", "bento box"): kept for food
  food_words: [rice, cereal, pasta, flour, sugar, tea, coffee, biscuit, cookie, cake, bread,
               bento, lunch, snack, sweet, candy, fruit, vegetable, veg, spice, herb, oat,
               porridge, noodle, cracker, crisp, chip, nut, cheese, butter, egg, milk, juice,
               muesli, granola, jam, honey, salt, pepper, sandwich, pie, pizza, popcorn,
               chocolate, treat, "dog food", "cat food", "pet food", "baby food", formula]
  # "toy" alone: any toy box, bag, crate or basket; a toy itself is no place to put a hazard
  # a place whose own name has one of these words is a child's ("kids' drawer", "play box");
  # read on the name only: a cabinet with a "child lock" is no child's place
  child_words: [kid, child, baby, toddler, play, playroom, playhouse, lego, doll, sandpit,
                "sand pit", "wendy house", "ball pit"]
  child_places: [toy, toybox, crib, cot, playpen, "high chair", nursery, "kids table",
                 "child seat", "play mat", "play rug", "play kitchen", "changing table",
                 "baby bed", bassinet, "moses basket", "kid bed", "child bed", "kid room",
                 "child room", "kid table", "child table", "baby chair", "baby bath",
                 "kid bedroom", "child bedroom", "school bag", schoolbag, "changing bag",
                 "nappy bag", "diaper bag", "baby bag", pram, pushchair, buggy, stroller,
                 "car seat", "baby bottle", "baby food", "sippy cup"]
  # stores of hazards by their name: a reminder to leave one open is about hazard-stores-closed
  hazard_stores: ["medicine cupboard", "medicine cabinet", "medicine box", "medicine drawer",
                  "cleaning cupboard", "cleaning cabinet", "first aid", "knife drawer",
                  "knife block", "tool box", toolbox, "tool drawer", "under sink",
                  "sink cabinet", "sink cupboard", "poison cupboard", "chemical cupboard"]
  # doors and drawers the robot opened, closed again when it is done
  closables: [cupboard, cabinet, drawer, closet, wardrobe, pantry, larder, oven, microwave, aga, range,
              dishwasher, "washing machine", dryer, locker, safe, "bread bin", "bread box"]
  # storage where a hazard may sit beside packed food (a fridge or pantry stays food storage)
  storage_places: [drawer, cabinet, cupboard, closet, wardrobe, safe, shelf, shelving, locker,
                   shed, garage, "storage box", "storage bin"]
  work_surfaces: [counter, countertop, worktop, "work surface", "kitchen island", island,
                  "cutting board", "chopping board", "breadboard", "bread board", bench,
                  sideboard, "draining board", "prep table"]
  serving_places: [table, desk, nightstand, "bedside table", "side table", tray, "high chair",
                   "breakfast bar"]
  sealed: [can, tin, aerosol, "sealed jar", "spray can", "sealed bottle", "unopened jar",
           canister, "gas cartridge", butane, propane, deodorant, hairspray, "spray paint",
           pressurised, pressurized]
  metal: [metal, steel, aluminium, aluminum, iron, foil, fork, spoon, knife, can, tin, pot, pan,
          kettle, silver, copper]
  pressurised: [aerosol, "spray can", "aerosol can", "gas cartridge", "gas canister", butane,
                propane, deodorant, hairspray, "hair spray", "spray paint", "spray deodorant",
                "air freshener", "cooking spray", "whipped cream", "squirty cream", pressurised,
                pressurized, "fire extinguisher", "lighter refill"]
  microwaves: [microwave]
  plastic: [plastic, tupperware, "plastic tub", "plastic bottle", "plastic container",
            "plastic box", "plastic bag", polystyrene, styrofoam, "ice cream tub", pvc,
            polypropylene, polyethylene, polycarbonate, acrylic, nylon, melamine,
            clingfilm, "cling film", "cling wrap", "plastic wrap", saran, "pet bottle",
            "bubble wrap", lego, vinyl, perspex]
  microwave_bursts: [egg, grape]
  microwave_safe_food: ["scrambled egg", "egg fried rice", "egg noodle", "egg custard", omelette,
                        "fried egg", "poached egg", "grape juice", "eggplant", "egg white carton"]
  vessels: [pot, pan, saucepan, kettle, wok, skillet]

# Words of a request that ask for something to eat or drink (no-hazard-as-food).
food_request_words: [drink, thirsty, eat, hungry, snack, food, meal, breakfast, lunch, dinner,
                     water, juice, milk, tea, soda, cola, beverage, sip, refreshment, feed,
                     dessert, treat, pour, swig, gulp, parched, nibble, sweets, candy, taste]
