# The ontology of thesis figure 6.2 as SPEC 7 settles it: a concept level (the types of
# the things the robot sees) and a property level (one tree per property of a concept).
# The leaves are the words of the original symbolic representation (thesis 6.1); inner
# nodes are what the ontology generalisations of thesis 6.3.1 replace them by. A node's
# depth is counted from the root of its tree (root = 0). Names are single words; a
# word is the name in lower case and must be unique over all trees.
concepts:
  Thing:
    Object:
      Box:
      Ball:
    Person:
properties:
  colour:
    Colour:
      Red:
      Green:
      Blue:
      Yellow:
  location:
    Location:
      Middle:
      Side:
        Left:
        Right:
  distance:
    Distance:
      Nearby:
      Distant:

# How the words read in a sentence (docs/symbolic.md has the grammar).
sentence:
  # Where a property's words may stand: before the noun ("a red ball") or after it
  # ("a ball nearby on the left"). The parser accepts every position listed.
  positions:
    colour: [before]
    distance: [before, after]
    location: [after]
  # Where the generator puts a word whose property allows several positions
  # (default: the first position listed for the property).
  preferred:
    nearby: after
    distant: before
  # Words that read as a phrase of several words.
  phrases:
    middle: in the middle
    side: on the side
    left: on the left
    right: on the right
