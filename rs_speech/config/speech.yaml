# The speech core (thesis 3.4): how the robot speaks, what it understands, and when it
# does not. The scene sentences of the grammar come from the ontology
# (rs_behavior_recovery/config/ontology.yaml: its leaves, phrases and synonyms).
voice:
  name: en-us+f2       # an espeak-ng voice with its variant (espeak-ng --voices); chosen on
                       # the tuning half of the round trip
  rate: 150            # words per minute
  pitch: 50
grammar:
  max_phrases: 3       # concepts in one heard scene sentence ("... and ... and ...")
# The recovery commands a person may say, each what it asks of the robot: a recovery
# solution (continue, push, ask, alternative_route) or stop (give up the recovery).
commands:
  push it: push
  ask the person: ask
  take another route: alternative_route
  go on: continue
  stop: stop
# A heard sentence with a lower confidence is not understood.
min_confidence: 0.01
apology: Sorry, I did not understand
