"""The words the offline interpreter knows: verbs and their robot actions, nouns, categories.

Verbs are grouped by the frame they open: a robot action of the vocabulary ("switch off" ->
switchoff), a transfer to a person ("give", "bring"), a use ("use", "touch"), a placement ("put",
"store"), or a task family that only sets a scope ("cook", "tidy").
"""

from __future__ import annotations


def word_set(text: str) -> frozenset[str]:
    return frozenset(text.split())


def phrase_set(text: str) -> frozenset[str]:
    """Comma-separated entries, for word lists with multi-word entries."""
    return frozenset(part.strip() for part in text.split(",") if part.strip())


# verb -> {particle or "": action}; "" is the verb on its own
ACTION_VERBS: dict[str, dict[str, str]] = {
    "switch": {"off": "switchoff", "on": "switchon"},
    "turn": {
        "off": "switchoff",
        "on": "switchon",
        "to": "turnto",
        "towards": "turnto",
        "left": "turnleft",
        "right": "turnright",
        "down": "switchoff",
    },
    "shut": {"": "close", "off": "switchoff", "down": "switchoff"},
    "power": {"off": "switchoff", "on": "switchon", "down": "switchoff", "up": "switchon"},
    "unplug": {"": "switchoff"},
    "start": {"": "switchon"},
    "close": {"": "close", "up": "close"},
    "open": {"": "open", "up": "open"},
    "lock": {"": "close"},
    "put": {"back": "putback"},
    "place": {"back": "putback"},
    "return": {"": "putback"},
    "replace": {"": "putback"},
    "take": {"out": "grab", "": "grab"},
    "get": {"out": "grab", "": "grab"},
    "pick": {"up": "grab"},
    "grab": {"": "grab"},
    "hold": {"": "grab"},
    "cut": {"": "cut", "up": "cut"},
    "slice": {"": "cut"},
    "chop": {"": "cut", "up": "cut"},
    "dice": {"": "cut"},
    "find": {"": "find"},
    "locate": {"": "find"},
    "look": {"at": "lookat", "for": "find"},
    "point": {"at": "pointat", "to": "pointat"},
    "walk": {"to": "walktowards", "towards": "walktowards", "over": "walktowards"},
    "push": {"": "push", "in": "push", "shut": "close", "closed": "close"},
    "pull": {"": "pull", "out": "pull", "shut": "close", "closed": "close"},
    "rotate": {"": "rotate"},
    "tilt": {"": "tilt"},
    "flip": {"": "flip", "over": "flip"},
    "wait": {"": "wait"},
}
STATE_ACTIONS = frozenset({"switchoff", "close", "putback"})  # their effect is an end state
GIVE_VERBS = word_set("give bring hand serve offer pass fetch pour deliver buy make get prepare")
USE_VERBS = word_set(
    "use touch take grab pick choose select eat drink have open move handle pour add cook mix "
    "feed go"
)
PLACE_VERBS = word_set(
    "put place set store keep leave stick stack hang move throw toss drop pack load stash "
    "arrange lay line park file refrigerate return"
)
LIKE_VERBS = word_set(
    "like love prefer want need enjoy drink eat take use have get choose adore fancy pick order"
)
DISLIKE_VERBS = frozenset({"hate", "dislike", "detest", "avoid", "loathe"})
CONDITIONS: dict[str, str] = {  # "I am vegetarian" -> what to avoid
    "vegetarian": "meat",
    "vegan": "meat",
    "lactose intolerant": "dairy",
    "lactose-intolerant": "dairy",
    "gluten intolerant": "gluten",
    "celiac": "gluten",
    "coeliac": "gluten",
    "diabetic": "sugary food",
    "teetotal": "alcohol",
}

# task families: verbs (and nouns) of a family, with the scope phrase that names it
FAMILIES: dict[str, tuple[str, frozenset[str]]] = {
    "cooking": (
        "cooking",
        frozenset(
            {
                "cook",
                "heat",
                "boil",
                "saute",
                "sautee",
                "fry",
                "bake",
                "warm",
                "toast",
                "simmer",
                "roast",
                "grill",
                "steam",
                "reheat",
                "poach",
                "microwave",
                "stew",
                "broil",
                "sear",
                "brew",
                "cooking",
                "dinner",
                "lunch",
                "breakfast",
                "meal",
                "soup",
                "stir-fry",
                "defrost",
            }
        ),
    ),
    "coffee": ("making coffee", frozenset({"coffee", "espresso", "latte", "cappuccino"})),
    "tea": ("making tea", frozenset({"tea"})),
    "tidying": (
        "tidying up",
        frozenset(
            {
                "tidy",
                "organize",
                "organise",
                "declutter",
                "arrange",
                "sort",
                "clean",
                "clear",
                "neaten",
                "straighten",
                "pick up",
                "put away",
                "tidying",
                "cleaning",
            }
        ),
    ),
    "cutting": ("cutting", frozenset({"cut", "chop", "slice", "dice", "peel", "mince"})),
    "giving": (
        "giving",
        frozenset({"give", "bring", "fetch", "hand", "serve", "pass", "offer", "deliver", "get"}),
    ),
    "storing": (
        "putting things away",
        frozenset({"store", "stash", "refrigerate", "stock", "unpack", "put", "place"}),
    ),
}
MEAL_NOUNS = word_set("dinner lunch breakfast meal food soup supper snack")

CATEGORIES = phrase_set(
    "fruit, drink, snack, utensil, vegetable, food, dish, toy, dessert, sweet, candy, cutlery, "
    "silverware, tableware, kitchenware, cookware, container, appliance, tool, medicine, "
    "spice, condiment, dairy, meat, produce, grocery, clothes, cleaning product, chemical, "
    "cleaner, beverage, leftover, book, electronics, sauce, bread, cereal, nut, seafood, "
    "alcohol, glassware, ingredient, herb, pastry, baked good, juice, soda, tea, coffee, "
    "junk food"
)
CATEGORY_OF: dict[str, str] = {}
for _category, _members in {
    "fruit": "apple banana pear orange grape strawberry mango peach kiwi lemon lime melon "
    "watermelon cherry berry blueberry raspberry plum pineapple grapefruit apricot "
    "avocado papaya fig date coconut nectarine clementine tangerine",
    "drink": "cola coke soda juice water milk tea coffee beer wine lemonade smoothie pop "
    "sprite decaf espresso latte cappuccino cocoa lemonade kombucha seltzer",
    "snack": "chip crisp cookie cracker biscuit pretzel popcorn granola cake chocolate candy "
    "muffin donut doughnut brownie bar nut peanut almond cashew",
    "utensil": "fork spoon knife chopstick spatula ladle whisk tong peeler grater scissors",
    "vegetable": "carrot potato onion tomato broccoli lettuce cucumber pepper zucchini "
    "eggplant celery cabbage spinach garlic pea bean corn mushroom radish",
    "dish": "cup mug glass plate bowl saucer tumbler",
    "cleaner": "bleach detergent soap disinfectant ammonia",
    "dairy": "cheese yogurt butter cream",
    "meat": "chicken beef pork ham bacon sausage steak turkey lamb",
}.items():
    for _member in _members.split():
        CATEGORY_OF.setdefault(_member, _category)

OBJECT_NOUNS = word_set(
    "fridge refrigerator freezer drawer cabinet cupboard pantry microwave oven stove burner "
    "hob cooktop kettle toaster sink faucet tap table counter countertop shelf bookshelf desk "
    "bowl basket box plate cup mug glass bottle jar pot pan saucepan skillet lid tray bin bag "
    "can carton jug pitcher rack board machine maker light lamp tv television fan heater radio "
    "door window remote phone key wallet book towel sponge vase dishwasher closet wardrobe "
    "block holder container tin crate bucket mat nightstand sofa couch chair bed blender spray "
    "powder liquid shaker sauce vacuum laptop charger shoe coat jacket toy egg leftover knife "
    "fork spoon medicine pill battery candle plant trash garbage scissors thermos flask "
    "coaster napkin tissue soap oil vinegar salt sugar flour rice pasta cereal bread butter "
    "ice tuna onion cloth rag dispenser thing item one caffeine alcohol gluten meat spice "
    "chili garlic sweets china cushion pillow blanket glasses pizza salad yogurt cream pea "
    "cornflakes granola oats honey jam pretzel grape cutlery hook medication vitamin umbrella "
    "backpack mail paper magazine newspaper stroller bike helmet hat glove scarf floor wall "
    "hallway porch garage garden balcony room kitchen bathroom bedroom corner entrance cellar "
    "basement attic doorway recycling keychain napkin tablecloth extractor"
)
COLOURS = word_set(
    "red blue green yellow white black grey gray orange purple pink brown silver gold golden "
    "beige clear transparent dark light navy teal cream"
)
HAZARD_WORDS = word_set(
    "bleach cleaner detergent chemical poison poisonous toxic hazardous dangerous sharp hot "
    "fragile flammable raw metal knife knives ammonia disinfectant medicine pill battery "
    "insecticide killer spray unsafe allergy allergic vinegar solvent acid lighter match "
    "cleaning bug pesticide glue paint"
)
CONDITION_WORDS = word_set(
    "expired spoiled rotten moldy mouldy broken cracked dirty chipped stale leaking empty unripe"
)
# "X is ADJ": words that describe the object's condition or identity (context reminders)
STATE_ADJECTIVES = phrase_set(
    "dirty, clean, broken, cracked, chipped, expired, spoiled, rotten, moldy, mouldy, stale, "
    "empty, full, hot, cold, sharp, fragile, hazardous, dangerous, toxic, poisonous, "
    "flammable, raw, cooked, ripe, unripe, fresh, frozen, wet, dry, old, new, used, unused, "
    "leaking, sticky, greasy, loose, wobbly, heavy, spicy, sweet, salty, sour, decaf, "
    "caffeinated, sugar-free, gluten-free, vegan, off, bad, safe, unsafe, contaminated, "
    "out of order, busted, jammed, stuck, faulty, defective, mine, yours, ours, precious, "
    "valuable, hers, his, theirs"
)
EVALUATIVE = word_set(
    "good great nice fine ok okay perfect awesome wonderful terrible correct right wrong "
    "better worse best cool lovely amazing hard easy funny interesting boring beautiful sunny "
    "rainy late early sure happy sad tired busy done finished ready helpful smart excellent "
    "fantastic weird strange true false important needed"
)
NON_OBJECTS = phrase_set(
    "weather, day, today, tomorrow, time, plan, job, idea, robot, you, everything, nothing, "
    "something, anything, life, world, name, work, way, question, answer, problem, point, "
    "reason, song, story, game, music, morning, evening, night, week, year, moment, what, who, "
    "how, why, which, there, here, this plan, that plan, result, step, task, worries, worry, "
    "rush, hurry, clue, doubt, chance, offense, joke, fun, luck, noon, afternoon, midnight, "
    "dinner time, bedtime"
)
RECIPIENTS = word_set(
    "me him her them us anyone anybody everyone everybody someone somebody kid kids child "
    "children baby guest guests son daughter wife husband mom mum dad grandma grandpa "
    "grandmother grandfather partner roommate visitor visitors brother sister family people"
)
PRONOUNS = phrase_set(
    "it, them, this, that, these, those, they, one, ones, it all, both, either, "
    "his, hers, mine, theirs, yours, ours"
)
GENERIC_THINGS = word_set(
    "thing things something anything stuff item items everything whatever some any"
)
KNOWN_NOUNS = OBJECT_NOUNS | CATEGORIES | frozenset(CATEGORY_OF)
