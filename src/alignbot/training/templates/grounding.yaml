# Questions and answers of the semantic-grounding set D_s, one entry per question kind.
# {placeholders} are filled in from the scene; every answer is a short sentence.
objects:
  question: "What objects are in the image?"
  answer: "The image shows {names}."
category:
  question: "Which objects in the image belong to the {category} category?"
  answer: "In the {category} category: {names}."
colour:
  question: "What colour is the {name}?"
  answer: "The {name} is {color}."
appearance:
  question: "What does the {name} look like?"
  answer: "The {name} has {details}."
location:
  question: "Where is the {name}?"
  answer: "The {name} is {relation} the {place}."
position:
  question: "Where in the image is the {name}?"
  answer: "The {name} is at the {vertical} {horizontal} of the image."
states:
  question: "What state is the {name} in?"
  answer: "The {name} is {states}."
state_yes:
  question: "Is the {name} {state}?"
  answer: "Yes, the {name} is {state}."
state_no:
  question: "Is the {name} {other}?"
  answer: "No, the {name} is {state}."
# the state a yes/no question asks about when it wants the answer "no"
opposites:
  open: closed
  closed: open
  "on": "off"
  "off": "on"
  clean: dirty
  dirty: clean
  full: empty
  empty: full
  hot: cold
  cold: hot
  cooked: raw
  raw: cooked
  wet: dry
  dry: wet
  plugged in: unplugged
  unplugged: plugged in
# where in the picture a box's centre lies, by thirds
thirds:
  horizontal: [left, centre, right]
  vertical: [top, middle, bottom]
