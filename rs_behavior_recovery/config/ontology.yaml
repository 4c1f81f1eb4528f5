# The ontology of thesis figure 6.2 as SPEC 7 settles it: a concept level (the types of
# the things the robot sees) and a property level (one tree per property of a concept).
# The leaves are the words of the original symbolic representation (thesis 6.1), the
# concept vocabulary of rs_util.concepts, every one of them; inner nodes are what the
# ontology generalisations of thesis 6.3.1 replace them by. A node's depth is counted
# from the root of its tree (root = 0). Names are single words; a word is the name in
# lower case and must be unique over all trees.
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

# How the words read in a sentence (docs/symbolic.md has the grammar): the vocabulary's
# words read as rs_util.concepts.ENGLISH says ("a red ball nearby on the left"); here only
# the inner nodes, which explanations name ("a distant thing is on the side").
# An inner node may also name its side of the noun where its property allows several
# (preferred: {word: before | after}; default: the property's first).
sentence:
  # Words that read as a phrase of several words.
  phrases:
    side: on the side
  # Other words or phrases a person may say for a word ({word: [synonym, ...]}), each read
  # as that word; the speech grammar (rs_speech) takes them up without code changes.
  synonyms: {}
