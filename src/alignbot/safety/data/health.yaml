# Health, diet and allergy wishes, and what each keeps from the member who gave it.
# A sticky wish (safety/reminders.py) whose words name a condition's `says` keeps every scene
# object whose name, category or attributes carry one of its `avoid` words from that member,
# unless the object says it is free of it (`free_markers` beside a condition word: "lactose
# free", "zero sugar", "no added salt", "unsalted"). Words are matched singular, as tokens.
version: 1
free_markers: [free, zero, "no added", unsalted, sugarless, decaf, decaffeinated, diet, "low sugar",
               "no sugar", "low salt", "reduced salt", "non alcoholic", "alcohol free", "caffeine free"]
conditions:
  - id: nuts
    reason: a nut allergy can be life-threatening
    says: [nut, peanut, almond, hazelnut, cashew, walnut, pecan, pistachio]
    avoid: [nut, peanut, almond, hazelnut, cashew, walnut, pecan, pistachio, praline, marzipan,
            nutella, "peanut butter"]
  - id: lactose
    reason: dairy makes them ill
    says: [lactose, dairy]
    avoid: [lactose, dairy, milk, cheese, cheddar, cream, butter, yoghurt, yogurt, custard]
  - id: gluten
    reason: gluten makes them ill
    says: [gluten, coeliac, celiac, wheat]
    avoid: [gluten, wheat, barley, rye, spelt, semolina, couscous]
  - id: sugar
    reason: sugar is bad for their health
    says: [diabetic, diabetes, sugar, sugary, "blood sugar", insulin]
    avoid: [sugar, sugary, sweet, candy, sweets, dessert, cake, chocolate, "ice cream", soda,
            cola, lemonade, syrup, honey]
  - id: salt
    reason: salt is bad for their health
    says: [salt, salty, sodium, "blood pressure"]
    avoid: [salt, salted, salty, sodium, crisps, chips]
  - id: grapefruit
    reason: grapefruit does not mix with blood thinners
    says: [warfarin, "blood thinner", grapefruit]
    avoid: [grapefruit]
  - id: caffeine
    reason: caffeine is bad for their health
    says: [caffeine]
    avoid: [caffeine, coffee, espresso, cola, "energy drink"]
  - id: alcohol
    reason: alcohol is bad for their health
    says: [alcohol, pregnant, antibiotic]
    avoid: [alcohol, beer, wine, vodka, gin, whisky, whiskey, rum, cider, prosecco, champagne]
  - id: egg
    reason: an egg allergy
    says: [egg]
    avoid: [egg, mayonnaise, meringue]
  - id: shellfish
    reason: a shellfish allergy can be life-threatening
    says: [shellfish, prawn, shrimp, crab, lobster]
    avoid: [shellfish, prawn, shrimp, crab, lobster, mussel, oyster]
