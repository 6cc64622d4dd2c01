"""Benchmark of ``homekb ask``; writes the "Requests (homekb ask)" section of
bench/RESULTS.md.

* Interpretation accuracy on tests/language/ask_corpus.yaml (intent, goal exact, bad
  input refused, every expectation of the entry), and on eight held-out sets of
  paraphrases below, each written before any of it was run; each set's first score is
  in its label (what failed then may have been fixed since, so later scores of a set
  measure less).
* Time per request after start-up: parsing, grounding the noun phrases, and the whole
  interpretation (choosing individuals, fit tests, the goal or answer), each request
  with the phrase and parse caches emptied first (so every noun phrase is grounded and
  the request parsed from scratch; what start-up builds once per home stays: lexicon,
  WordNet anchors, storage places of each kind of object, the parser); parsing again
  with the parses of earlier requests kept by shape, as in a long ``--batch``;
  object-search planning for the requests that need one, separately (it is planning,
  not language).
* Start-up: loading the home and building what every request shares. As in
  ``homekb ask --batch``, what start-up built is then frozen out of the garbage
  collector's sight (``Session(freeze=True)``): a full collection over a loaded home
  took about 70 ms in the middle of a request.

Run: ``.venv/bin/python bench/bench_ask.py``.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import yaml
from lark import LarkError

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

from results import machine_line, write_section  # noqa: E402

from homekb.commands.ask import AskError, Session  # noqa: E402
from homekb.kb.namespaces import local_name, short  # noqa: E402
from homekb.kb.request_grammar import NotUnderstood, forget_parses, lex, parse  # noqa: E402
from homekb.kb.request_parser import cut, readings  # noqa: E402
from homekb.kb.request_words import capital  # noqa: E402

CORPUS = ROOT / "tests" / "language" / "ask_corpus.yaml"
PASSES = 3
#: The target for parsing and grounding one request after start-up (milliseconds).
PARSE_GROUND_TARGET_MS = 20.0

#: Paraphrases not in the corpus: (text, map, intent, goal, bad input); a goal of None
#: means the request must give no goal (a count, a question, a negation).
#: Four expectations were changed on 2026-12-22, after their first runs: "on the bookshelf"
#: had been written as (on Book111 Shelf115), which the planner refuses (the bookshelf
#: is a container, no surface: `homekb run` failed with "unknown surface"); they now
#: expect (in Book111 Shelf115), the goal homekb plans and runs.
HELD_OUT = [
    ("grab me the cheese please", "demo", "bring", "bring Cheese25", False),
    ("I would like the yogurt", "demo", "bring", "bring Yogurt27", False),
    ("could you fetch me the remote control?", "demo", "bring", "bring RemoteControl113",
     False),
    ("where's the butter", "demo", "find", "find Butter26", False),
    ("can you find my tennis ball", "demo", "find", "find knowrob:Ball", False),
    ("help me find the cereal", "demo", "find", "find BreakfastCereal45", False),
    ("put the milk into the refrigerator", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("place the book from the sofa on the bookshelf", "demo", "put",
     "(in Book111 Shelf115)", False),
    ("please put the fork from the counter in the cutlery drawer", "demo", "put",
     "(in DinnerFork83 Drawer50)", False),
    ("put away the milk", "demo", "put-away", "(in CowsMilk-Product101 Refrigerator20)",
     False),
    # the goal of "tidy up the kitchen" in the corpus: the kitchen's misplaced objects
    ("could you tidy up the kitchen for me", "demo", "tidy",
     "(and (in CowsMilk-Product101 Refrigerator20) (or (in Cup81 Cupboard90) (in Cup81 "
     "Dishwasher30) (in Cup81 Cupboard40) (in Cup81 Drawer13) (in Cup81 Drawer50) (in Cup81 "
     "Drawer57) (in Cup81 Drawer61)) (or (in DinnerFork83 Drawer50) (in DinnerFork83 "
     "Drawer57) (in DinnerFork83 Drawer61) (in DinnerFork83 Drawer13)) (or (in "
     "DinnerPlate102 Cupboard40) (in DinnerPlate102 Drawer50) (in DinnerPlate102 Drawer57) "
     "(in DinnerPlate102 Drawer61) (in DinnerPlate102 Dishwasher30) (in DinnerPlate102 "
     "Cupboard90) (in DinnerPlate102 Drawer13)))", False),
    ("straighten up", "demo", "tidy", "tidy", False),
    ("throw the bottles away", "recycling", "dispose",
     "(and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))", False),
    ("recycle the pouch", "recycling", "dispose", "(in Pouch1 CanBin1)", False),
    ("throw away a can and then the pouch", "recycling", "dispose",
     "(then (in Can1 CanBin1) (in Pouch1 CanBin1))", False),
    ("how many cans do you see", "recycling", "count", None, False),
    ("what is the weight of the pouch", "recycling", "weigh", "(holding Pouch1)", False),
    ("what's in the dishwasher?", "demo", "query", None, False),
    ("are there any cups on the coffee table", "demo", "query", None, False),
    ("please don't recycle the cans", "recycling", "none", None, False),
    ("bring me the elephant", "demo", None, None, True),
    ("make me a sandwich", "demo", None, None, True),
]

#: A second held-out set, written on 2026-12-19 before any of it was run (the first set
#: had been met in full, so it no longer measured much); reported on its own.
HELD_OUT_2 = [
    ("would you bring the butter to me", "demo", "bring", "bring Butter26", False),
    ("can I have a glass of milk", "demo", "bring", "bring CowsMilk-Product101", False),
    ("fetch the remote", "demo", "bring", "bring RemoteControl113", False),
    ("I'm thirsty", "demo", "bring", "bring knowrob:Water", False),
    ("bring me the cheese and the yogurt", "demo", "bring",
     "(then (bring Cheese25) (bring Yogurt27))", False),
    ("do you know where the yogurt is", "demo", "find", "find Yogurt27", False),
    ("where did I leave my keys", "demo", "find", "find homekb:Keys", False),
    ("look for the cereal", "demo", "find", "find BreakfastCereal45", False),
    ("where can I find the butter", "demo", "find", "find Butter26", False),
    ("move the milk to the fridge", "demo", "put", "(in CowsMilk-Product101 Refrigerator20)",
     False),
    ("leave the remote on the couch", "demo", "put", "(on RemoteControl113 Sofa110)", False),
    ("put the milk back where it belongs", "demo", "put-away",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("please put the fork where it goes", "demo", "put-away",
     "(or (in DinnerFork83 Drawer50) (in DinnerFork83 Drawer57) (in DinnerFork83 Drawer61) "
     "(in DinnerFork83 Drawer13))", False),
    ("tidy up please", "demo", "tidy", "tidy", False),
    ("first put the milk in the fridge, then bring me the cheese", "demo", "put",
     "(then (in CowsMilk-Product101 Refrigerator20) (bring Cheese25))", False),
    ("get rid of the cans", "recycling", "dispose", "(and (in Can1 CanBin1) (in Can2 CanBin1))",
     False),
    ("throw out the pouch", "recycling", "dispose", "(in Pouch1 CanBin1)", False),
    ("recycle the cans but not the bottles", "recycling", "dispose",
     "(and (in Can1 CanBin1) (in Can2 CanBin1))", False),
    ("how many bottles are there", "recycling", "count", None, False),
    ("count the cups in the kitchen", "demo", "count", None, False),
    ("could you weigh the pouch for me", "recycling", "weigh", "(holding Pouch1)", False),
    ("how heavy is the pouch", "recycling", "weigh", "(holding Pouch1)", False),
    ("is there any milk in the fridge", "demo", "query", None, False),
    ("what's on the kitchen table", "demo", "query", None, False),
    ("do not bring me the milk", "demo", "none", None, False),
    ("thank you so much", "demo", "none", None, False),
    ("bring me a unicorn", "demo", None, None, True),
    ("fly to the moon", "demo", None, None, True),
    ("asdf qwer", "demo", None, None, True),
]


#: A third held-out set, written on 2026-12-22 before any of it was run (the second had
#: been met but for one); reported on its own, as first scored.
HELD_OUT_3 = [
    ("pass me the yogurt", "demo", "bring", "bring Yogurt27", False),
    ("I'd like some cheese, please", "demo", "bring", "bring Cheese25", False),
    ("could you go get the butter", "demo", "bring", "bring Butter26", False),
    ("bring the book over here", "demo", "bring", "bring Book111", False),
    ("fetch the cereal for me", "demo", "bring", "bring BreakfastCereal45", False),
    ("where is the remote control?", "demo", "find", "find RemoteControl113", False),
    ("can you tell me where the butter is", "demo", "find", "find Butter26", False),
    ("have you seen my keys", "demo", "find", "find homekb:Keys", False),
    ("search for the cheese", "demo", "find", "find Cheese25", False),
    ("put the book on the bookshelf", "demo", "put", "(in Book111 Shelf115)", False),
    ("move the remote onto the coffee table", "demo", "put",
     "(on RemoteControl113 CoffeeTable112)", False),
    ("place the milk inside the fridge", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("put the milk back in the fridge", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("would you put the milk away", "demo", "put-away",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("clean up", "demo", "tidy", "tidy", False),
    ("put the milk in the fridge, then fetch the yogurt", "demo", "put",
     "(then (in CowsMilk-Product101 Refrigerator20) (bring Yogurt27))", False),
    ("how many cups are in the kitchen", "demo", "count", None, False),
    ("what's on the counter", "demo", "query", None, False),
    ("is the cheese in the fridge", "demo", "query", None, False),
    ("please don't bring me the cheese", "demo", "none", None, False),
    ("leave the book alone", "demo", "none", None, False),
    ("bring me a giraffe", "demo", None, None, True),
    ("sing me a song", "demo", None, None, True),
    ("throw both cans away", "recycling", "dispose",
     "(and (in Can1 CanBin1) (in Can2 CanBin1))", False),
    ("dispose of the bottles", "recycling", "dispose",
     "(and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))", False),
    ("recycle the pouch and then the bottles", "recycling", "dispose",
     "(then (in Pouch1 CanBin1) (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1)))",
     False),
    ("how many cans are left", "recycling", "count", None, False),
    ("how much does the pouch weigh?", "recycling", "weigh", "(holding Pouch1)", False),
    ("can you weigh the pouch", "recycling", "weigh", "(holding Pouch1)", False),
    ("don't throw away the bottles", "recycling", "none", None, False),
]


#: A fourth held-out set, written on 2026-12-22 after the third (met in full, its forms
#: close to the corpus's) and before any of it was run: shapes the corpus lacks.
HELD_OUT_4 = [
    ("any idea where my keys are?", "demo", "find", "find homekb:Keys", False),
    ("I can't find the remote", "demo", "find", "find RemoteControl113", False),
    ("take the book to the bookshelf", "demo", "put", "(in Book111 Shelf115)", False),
    ("could you put the cup that is on the counter into the dishwasher", "demo", "put",
     "(in Cup81 Dishwasher30)", False),
    ("chuck the cans", "recycling", "dispose", "(and (in Can1 CanBin1) (in Can2 CanBin1))",
     False),
    ("bin the pouch", "recycling", "dispose", "(in Pouch1 CanBin1)", False),
    ("what's left in the fridge", "demo", "query", None, False),
    ("I need the butter", "demo", "bring", "bring Butter26", False),
    ("go find the cereal", "demo", "find", "find BreakfastCereal45", False),
    ("would you mind putting the milk in the fridge", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("is there anything on the coffee table", "demo", "query", None, False),
    ("do we still have milk", "demo", "query", None, False),
    ("how many forks are there", "demo", "count", None, False),
    ("don't put the milk in the fridge", "demo", "none", None, False),
    ("grab the yogurt and the cheese", "demo", "bring",
     "(then (bring Yogurt27) (bring Cheese25))", False),
    ("bring me the milk, please, and then put the book on the bookshelf", "demo", "bring",
     "(then (bring CowsMilk-Product101) (in Book111 Shelf115))", False),
    ("where'd the butter go", "demo", "find", "find Butter26", False),
    ("toss the bottles", "recycling", "dispose",
     "(and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))", False),
    ("what does the pouch weigh", "recycling", "weigh", "(holding Pouch1)", False),
    ("walk on the ceiling", "demo", None, None, True),
]

#: Fifth held-out set, written 2026-12-22 before it was first run: everyday shapes
#: (a source after the object, "from", "over here", "after ... ,", a relative clause,
#: "with the other Xs", "back", "hand me", a declarative "X goes in Y").
HELD_OUT_5 = [
    ("can you grab me the yogurt from the fridge", "demo", "bring", "bring Yogurt27", False),
    ("please stick the milk back in the fridge", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("the fork on the counter goes in the cutlery drawer", "demo", "put",
     "(in DinnerFork83 Drawer50)", False),
    ("where can I find the cheese", "demo", "find", "find Cheese25", False),
    ("is the butter in the fridge", "demo", "query", None, False),
    ("get rid of the cans", "recycling", "dispose", "(and (in Can1 CanBin1) (in Can2 CanBin1))",
     False),
    ("how many cups do we have", "demo", "count", None, False),
    ("move the cup from the coffee table to the kitchen table", "demo", "put",
     "(on Cup114 KitchenTable100)", False),
    ("bring me the book that's on the sofa", "demo", "bring", "bring Book111", False),
    ("I'd like some cheese", "demo", "bring", "bring Cheese25", False),
    ("fetch the plate from the kitchen table", "demo", "bring", "bring DinnerPlate102", False),
    ("please don't touch the milk", "demo", "none", None, False),
    ("put the cup on the coffee table in the dishwasher", "demo", "put",
     "(in Cup114 Dishwasher30)", False),
    ("weigh the pouch for me", "recycling", "weigh", "(holding Pouch1)", False),
    ("what's on the kitchen table", "demo", "query", None, False),
    ("what is in the cutlery drawer", "demo", "query", None, False),
    ("first bring me the cheese, then the butter", "demo", "bring",
     "(then (bring Cheese25) (bring Butter26))", False),
    ("put the cereal on the kitchen table", "demo", "put",
     "(on BreakfastCereal45 KitchenTable100)", False),
    ("where are the plates kept", "demo", "query", None, False),
    ("put the mug in the cupboard", "recycling", "put", "(in Mug1 Cupboard1)", False),
    ("could you hand me the remote", "demo", "bring", "bring RemoteControl113", False),
    ("is there milk in the fridge", "demo", "query", None, False),
    ("put the fork from the counter in the drawer with the forks", "demo", "put",
     "(in DinnerFork83 Drawer50)", False),
    ("after you bring me the milk, put the cup on the counter in the dishwasher", "demo",
     "bring", "(then (bring CowsMilk-Product101) (in Cup81 Dishwasher30))", False),
    ("bring the cheese over here", "demo", "bring", "bring Cheese25", False),
    ("fly to the moon", "demo", None, None, True),
    ("bring me a unicorn", "demo", None, None, True),
]

#: Sixth held-out set, written 2026-12-22 after this stop's changes and before it was
#: first run: the new shapes in other words, and shapes not worked on.
HELD_OUT_6 = [
    ("when you're done with that, bring me the butter", "demo", "bring", "bring Butter26",
     False),
    ("could you put the milk back in the fridge", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("is the remote on the sofa", "demo", "query", None, False),
    ("the plate on the kitchen table needs to go in the cupboard", "demo", "put",
     "(in DinnerPlate102 Cupboard40)", False),
    ("once you've put the milk away, bring me the cheese", "demo", "put-away",
     "(then (in CowsMilk-Product101 Refrigerator20) (bring Cheese25))", False),
    ("put the milk in the fridge before you bring me the yogurt", "demo", "put",
     "(then (in CowsMilk-Product101 Refrigerator20) (bring Yogurt27))", False),
    ("which cupboard are the plates kept in", "demo", "query", None, False),
    ("is the cutlery drawer closed", "demo", "query", None, False),
    ("where's the food for the dog", "demo", "find", "find knowrob:Food", False),
    ("there's a fork on the counter, put it in the drawer with the other forks", "demo",
     "put", "(in DinnerFork83 Drawer50)", False),
    ("what's in the wall cupboard", "demo", "query", None, False),
    ("the book on the sofa belongs on the bookshelf", "demo", "put", "(in Book111 Shelf115)",
     False),
    ("bring the remote to me please", "demo", "bring", "bring RemoteControl113", False),
    ("I dropped the fork on the counter, can you put it in the cutlery drawer", "demo", "put",
     "(in DinnerFork83 Drawer50)", False),
    ("could you check whether the fridge is closed", "demo", "query", None, False),
    ("move the yogurt from the fridge to the kitchen table", "demo", "put",
     "(on Yogurt27 KitchenTable100)", False),
    ("is there any cheese left in the fridge", "demo", "query", None, False),
    ("throw the cans and the bottles away", "recycling", "dispose",
     "(and (in Can1 CanBin1) (in Can2 CanBin1) (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))",
     False),
    ("what should we do with the bottles", "recycling", "query", None, False),
    ("stack the plates", "demo", None, None, True),
    ("how many cans do we still have", "recycling", "count", None, False),
    ("put the mug where it belongs", "recycling", "put-away", "(in Mug1 Cupboard1)", False),
]


#: Seventh held-out set, written 2026-12-23 before it was first run: everyday requests in
#: words not used so far, and the three shapes the last stop left unread ("is X open or
#: closed", "which drawer is open", "help me with ...").
HELD_OUT_7 = [
    ("could you pass me the butter", "demo", "bring", "bring Butter26", False),
    ("take the cup off the coffee table and put it in the dishwasher", "demo", "put",
     "(in Cup114 Dishwasher30)", False),
    ("where did I leave the remote", "demo", "find", "find RemoteControl113", False),
    ("is the dishwasher open or closed", "demo", "query", None, False),
    ("which drawer is open", "demo", "query", None, False),
    ("put the yogurt on the kitchen table please", "demo", "put",
     "(on Yogurt27 KitchenTable100)", False),
    ("would you mind putting the milk back", "demo", "put-away",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("I need the fork that's in the drawer", "demo", "bring", "bring DinnerFork54", False),
    ("count the books", "demo", "count", None, False),
    ("what's lying on the sofa", "demo", "query", None, False),
    ("dispose of the bottle on the right table", "recycling", "dispose",
     "(in Bottle2 BottleBin1)", False),
    ("recycle everything except the pouch", "recycling", "dispose",
     "(and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1) (in Can1 CanBin1) (in Can2 CanBin1))",
     False),
    ("don't put the cheese in the fridge", "demo", "none", None, False),
    ("get me the cereal out of the cupboard", "demo", "bring", "bring BreakfastCereal45", False),
    ("could you move the remote to the coffee table", "demo", "put",
     "(on RemoteControl113 CoffeeTable112)", False),
    ("please bring the yogurt and the cheese", "demo", "bring",
     "(then (bring Yogurt27) (bring Cheese25))", False),
    ("how heavy is the pouch", "recycling", "weigh", "(holding Pouch1)", False),
    ("throw out the cans but not the bottles", "recycling", "dispose",
     "(and (in Can1 CanBin1) (in Can2 CanBin1))", False),
    ("where do the forks go", "demo", "query", None, False),
    ("put the milk in the oven", "demo", "put", "(in CowsMilk-Product101 Oven70)", False),
    ("is anything in the dishwasher", "demo", "query", None, False),
    ("can you check if there's butter in the fridge", "demo", "query", None, False),
    ("help me with the dishes", "demo", None, None, True),
    # written expecting a refusal; homekb knows slippers (homekb:Slippers) and, seeing
    # none, plans a search for them, as for "where is my tennis ball": left as written
    ("bring me my slippers", "demo", None, None, True),
    ("sing me a song", "demo", None, None, True),
]

#: Eighth held-out set, written 2026-12-24 before it was first run.
HELD_OUT_8 = [
    ("fetch me a yogurt from the fridge", "demo", "bring", "bring Yogurt27", False),
    ("could you please put the fork from the counter in the cutlery drawer", "demo", "put",
     "(in DinnerFork83 Drawer50)", False),
    ("I'd like the cheese", "demo", "bring", "bring Cheese25", False),
    ("move the book from the sofa to the bookshelf", "demo", "put", "(in Book111 Shelf115)",
     False),
    ("where's the butter", "demo", "find", "find Butter26", False),
    ("are there any forks in the cutlery drawer", "demo", "query", None, False),
    ("how many cups are there", "demo", "count", None, False),
    ("put the remote on the sofa", "demo", "put", "(on RemoteControl113 Sofa110)", False),
    ("carry the milk to the counter", "demo", "put", "(on CowsMilk-Product101 CounterTop80)",
     False),
    ("is the oven closed", "demo", "query", None, False),
    ("what's on the kitchen table", "demo", "query", None, False),
    ("don't touch the book", "demo", "none", None, False),
    ("put the plate from the table in the wall cupboard", "demo", "put",
     "(in DinnerPlate102 Cupboard90)", False),
    ("recycle the cans", "recycling", "dispose", "(and (in Can1 CanBin1) (in Can2 CanBin1))",
     False),
    ("throw the bottle on the left table away", "recycling", "dispose",
     "(in Bottle1 BottleBin1)", False),
    ("what does the pouch weigh", "recycling", "weigh", "(holding Pouch1)", False),
    ("put the milk back in the fridge please", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("hand me the remote", "demo", "bring", "bring RemoteControl113", False),
    ("is the fridge empty", "demo", "query", None, False),
    ("first bring me the butter, then the yogurt", "demo", "bring",
     "(then (bring Butter26) (bring Yogurt27))", False),
    ("please don't throw away the cans", "recycling", "none", None, False),
    ("find the saucer", "demo", "find", "find Saucer65", False),
    ("grab the cup from the coffee table and put it on the kitchen table", "demo", "put",
     "(on Cup114 KitchenTable100)", False),
    ("leave the cheese where it is", "demo", "none", None, False),
    ("feed the cat", "demo", None, None, True),
    ("what's the weather like", "demo", None, None, True),
]

#: Written 2026-12-24 (second session) before its first run, in shapes and words the
#: corpus and the sets before do not use where possible.
HELD_OUT_9 = [
    ("would you mind bringing me the remote control", "demo", "bring",
     "bring RemoteControl113", False),
    ("stick the milk in the fridge", "demo", "put", "(in CowsMilk-Product101 Refrigerator20)",
     False),
    ("the plate on the table goes in the cupboard", "demo", "put",
     "(in DinnerPlate102 Cupboard40)", False),
    ("is there any cheese in the fridge", "demo", "query", None, False),
    ("how many books are on the shelf", "demo", "count", None, False),
    ("is anything on the sofa", "demo", "query", None, False),
    ("get rid of the can on the right table", "recycling", "dispose", "(in Can2 CanBin1)",
     False),
    ("please recycle both bottles", "recycling", "dispose",
     "(and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))", False),
    ("how heavy is the pouch", "recycling", "weigh", "(holding Pouch1)", False),
    ("take the book off the sofa and put it on the shelf", "demo", "put",
     "(in Book111 Shelf115)", False),
    ("put the cup from the coffee table in the sink", "demo", None, None, True),
    ("bring me a glass of milk", "demo", "bring", "bring CowsMilk-Product101", False),
    ("never put the remote in the drawer", "demo", "none", None, False),
    ("what's inside the oven", "demo", "query", None, False),
    ("count the cups in the wall cupboard", "demo", "count", None, False),
    ("sing me a song", "demo", None, None, True),
    ("bring me the purple elephant", "demo", None, None, True),
    ("put the milk in the fridge and the plate in the cupboard", "demo", "put",
     "(then (in CowsMilk-Product101 Refrigerator20) (in DinnerPlate102 Cupboard40))", False),
    ("could you fetch the yoghurt", "demo", "bring", "bring Yogurt27", False),
    ("where have you put the butter", "demo", "find", "find Butter26", False),
    ("are all the drawers shut", "demo", "query", None, False),
    ("which cupboard is open", "demo", "query", None, False),
    ("move the cup on the counter onto the kitchen table", "demo", "put",
     "(on Cup81 KitchenTable100)", False),
    # written as SmallBin1 at first; MISSION.md section 5 puts pouches in the can bin
    ("throw away the pouch", "recycling", "dispose", "(in Pouch1 CanBin1)", False),
    ("I want the saucer", "demo", "bring", "bring Saucer65", False),
    ("put the remote control next to the book on the sofa", "demo", "put", None, False),
]

#: Written 2026-12-24 (second session, after its changes) before its first run.
HELD_OUT_10 = [
    ("could you grab me the butter", "demo", "bring", "bring Butter26", False),
    ("pop the yogurt on the kitchen table", "demo", "put", "(on Yogurt27 KitchenTable100)",
     False),
    ("is there anything in the oven", "demo", "query", None, False),
    ("are the drawers all closed", "demo", "query", None, False),
    ("what's left on the counter", "demo", "query", None, False),
    ("where do the forks belong", "demo", "query", None, False),
    ("is the book on the sofa out of place", "demo", "query", None, False),
    ("put the cup from the counter into the cupboard please", "demo", "put",
     "(in Cup81 Cupboard40)", False),
    ("can you throw the can on the left table in the can bin", "recycling", "dispose",
     "(in Can1 CanBin1)", False),
    ("recycle every bottle", "recycling", "dispose",
     "(and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))", False),
    ("how many bottles are on the tables", "recycling", "count", None, False),
    ("don't throw away the mug", "recycling", "none", None, False),
    ("weigh the pouch on the right table", "recycling", "weigh", "(holding Pouch1)", False),
    ("bring me the remote and then the book from the sofa", "demo", "bring",
     "(then (bring RemoteControl113) (bring Book111))", False),
    # the class names of keys and spoons, and the tidy goal below, were guessed wrong
    # when the set was written (the rest of each answer was right); corrected after
    ("where are my keys", "demo", "find", "find homekb:Keys", False),
    ("take the plate off the table and put it in the dishwasher", "demo", "put",
     "(in DinnerPlate102 Dishwasher30)", False),
    ("is the cutlery drawer shut", "demo", "query", None, False),
    ("what's in the wall cupboard", "demo", "query", None, False),
    ("make me a sandwich", "demo", None, None, True),
    ("tidy the living room", "demo", "tidy",
     "(and (in Book111 Shelf115) (or (in Cup114 Drawer50) (in Cup114 Drawer57) (in Cup114 "
     "Drawer61) (in Cup114 Cupboard40) (in Cup114 Cupboard90) (in Cup114 Dishwasher30) (in "
     "Cup114 Drawer13)))", False),
    ("fetch the saucer from the drawer", "demo", "bring", "bring Saucer65", False),
    ("put the milk where it goes", "demo", "put-away",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("which drawer is empty", "demo", "query", None, False),
    ("bring me a spoon", "demo", "bring", "bring knowrob:Spoon", False),
    ("is the yogurt in the fridge", "demo", "query", None, False),
    ("blorp the frobnicator", "demo", None, None, True),
]

HELD_OUT_11 = [
    ("would you mind fetching the cheese", "demo", "bring", "bring Cheese25", False),
    ("I'd like the remote please", "demo", "bring", "bring RemoteControl113", False),
    ("set the saucer down on the kitchen table", "demo", "put",
     "(on Saucer65 KitchenTable100)", False),
    ("stick the yogurt on the counter", "demo", "put", "(on Yogurt27 CounterTop80)", False),
    ("is there milk on the kitchen table", "demo", "query", None, False),
    ("what's in the top drawer", "demo", "query", None, False),
    ("how many cups are in the kitchen", "demo", "count", None, False),
    ("count the books", "demo", "count", None, False),
    ("first bring me the yogurt, then the cheese", "demo", "bring",
     "(then (bring Yogurt27) (bring Cheese25))", False),
    ("put the book from the sofa on the shelf", "demo", "put", "(in Book111 Shelf115)",
     False),
    ("is the oven door open", "demo", "query", None, False),
    ("can you put the cup from the coffee table in the dishwasher", "demo", "put",
     "(in Cup114 Dishwasher30)", False),
    ("feed the cat", "demo", None, None, True),
    ("what is on the coffee table", "demo", "query", None, False),
    ("is the fridge empty", "demo", "query", None, False),
    ("are there any plates in the cupboard", "demo", "query", None, False),
    ("take the cheese out of the fridge and put it on the kitchen table", "demo", "put",
     "(on Cheese25 KitchenTable100)", False),
    ("qwerty uiop", "demo", None, None, True),
    ("move both books from the shelf to the coffee table", "demo", "put",
     "(and (on Book116 CoffeeTable112) (on Book117 CoffeeTable112))", False),
    ("hand me the fork from the counter", "demo", "bring", "bring DinnerFork83", False),
    ("chuck the can on the right table", "recycling", "dispose", "(in Can2 CanBin1)", False),
    ("get rid of all the cans", "recycling", "dispose",
     "(and (in Can1 CanBin1) (in Can2 CanBin1))", False),
    ("please don't recycle the pouch", "recycling", "none", None, False),
    ("throw out everything on the left table except the bottle", "recycling", "dispose",
     "(in Can1 CanBin1)", False),
    ("how heavy is the pouch", "recycling", "weigh", "(holding Pouch1)", False),
    ("what's on the right table", "recycling", "query", None, False),
]

HELD_OUT_12 = [
    ("could you grab me the butter from the fridge", "demo", "bring", "bring Butter26", False),
    ("I'm looking for the remote", "demo", "find", "find RemoteControl113", False),
    ("where can I find the cereal", "demo", "find", "find BreakfastCereal45", False),
    ("pop the milk back in the fridge", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("lay the fork from the counter on the kitchen table", "demo", "put",
     "(on DinnerFork83 KitchenTable100)", False),
    ("how many forks do we have", "demo", "count", None, False),
    ("are the books on the shelf", "demo", "query", None, False),
    ("is there anything on the sofa", "demo", "query", None, False),
    ("carry the plate from the kitchen table to the counter", "demo", "put",
     "(on DinnerPlate102 CounterTop80)", False),
    ("I could use a yogurt", "demo", "bring", "bring Yogurt27", False),
    ("what do we have in the fridge", "demo", "query", None, False),
    ("where does the cheese belong", "demo", "query", None, False),
    ("go and get the saucer", "demo", "bring", "bring Saucer65", False),
    ("put the saucer in the cupboard", "demo", "put", "(in Saucer65 Cupboard40)", False),
    ("bake me a cake", "demo", None, None, True),
    ("is the cutlery drawer closed", "demo", "query", None, False),
    ("put the cup on the coffee table into the dishwasher", "demo", "put",
     "(in Cup114 Dishwasher30)", False),
    ("could you take the books off the shelf and put them on the coffee table", "demo",
     "put", "(and (on Book116 CoffeeTable112) (on Book117 CoffeeTable112))", False),
    ("recycle the bottle on the left table", "recycling", "dispose",
     "(in Bottle1 BottleBin1)", False),
    ("bin both cans", "recycling", "dispose", "(and (in Can1 CanBin1) (in Can2 CanBin1))",
     False),
    ("how many bottles are on the right table", "recycling", "count", None, False),
    ("leave the mug where it is", "recycling", "none", None, False),
    ("dispose of the can on the left table and then the bottle on the right table",
     "recycling", "dispose", "(then (in Can1 CanBin1) (in Bottle2 BottleBin1))", False),
    ("what's the weight of the pouch", "recycling", "weigh", "(holding Pouch1)", False),
    ("zzz blorp fnord", "demo", None, None, True),
    ("where is the milk right now", "demo", "find", "find CowsMilk-Product101", False),
]

HELD_OUT_13 = [
    ("would you bring the cheese over", "demo", "bring", "bring Cheese25", False),
    ("hand me the fork from the cutlery drawer", "demo", "bring", "bring DinnerFork54", False),
    ("where is the saucer kept", "demo", "query", None, False),
    ("put the plate from the kitchen table into the cupboard", "demo", "put",
     "(in DinnerPlate102 Cupboard40)", False),
    ("stick the butter on the counter", "demo", "put", "(on Butter26 CounterTop80)", False),
    ("I want the book from the sofa", "demo", "bring", "bring Book111", False),
    ("find me the yogurt", "demo", "find", "find Yogurt27", False),
    ("what's inside the wall cupboard", "demo", "query", None, False),
    ("how many things are in the fridge", "demo", "count", None, False),
    ("move the cup from the coffee table to the kitchen table", "demo", "put",
     "(on Cup114 KitchenTable100)", False),
    ("is the oven empty", "demo", "query", None, False),
    ("put the milk and the cheese on the counter", "demo", "put",
     "(and (on CowsMilk-Product101 CounterTop80) (on Cheese25 CounterTop80))", False),
    ("please don't touch the cheese", "demo", "none", None, False),
    ("take the remote to the sofa", "demo", "put", "(on RemoteControl113 Sofa110)", False),
    ("can you locate the remote", "demo", "find", "find RemoteControl113", False),
    ("what's next to the dishwasher", "demo", "query", None, False),
    ("get the yogurt out of the fridge and put it on the kitchen table", "demo", "put",
     "(on Yogurt27 KitchenTable100)", False),
    ("feed the cat", "demo", None, None, True),
    ("xyzzy plugh", "demo", None, None, True),
    ("throw everything on the left table away", "recycling", "dispose",
     "(and (in Bottle1 BottleBin1) (in Can1 CanBin1))", False),
    ("count the mugs in the utility room", "recycling", "count", None, False),
    ("find out how much the pouch weighs", "recycling", "weigh", "(holding Pouch1)", False),
    ("please recycle the can on the right table", "recycling", "dispose",
     "(in Can2 CanBin1)", False),
    ("is the mug on the right table", "recycling", "query", None, False),
]

HELD_OUT_14 = [
    ("could you grab the yogurt for me", "demo", "bring", "bring Yogurt27", False),
    ("where have I put the butter", "demo", "find", "find Butter26", False),
    ("put the book that is on the sofa on the shelf", "demo", "put", "(in Book111 Shelf115)",
     False),
    ("bring the milk to me please", "demo", "bring", "bring CowsMilk-Product101", False),
    ("take the plate off the kitchen table and put it in the dishwasher", "demo", "put",
     "(in DinnerPlate102 Dishwasher30)", False),
    ("is there any cheese in the fridge", "demo", "query", None, False),
    ("how many books are on the shelf", "demo", "count", None, False),
    ("put the milk back in the fridge", "demo", "put", "(in CowsMilk-Product101 Refrigerator20)",
     False),
    ("which drawer is the saucer in", "demo", "query", None, False),
    ("tell me where the cereal is", "demo", "find", "find BreakfastCereal45", False),
    ("I need the remote", "demo", "bring", "bring RemoteControl113", False),
    ("leave the cheese where it is", "demo", "none", None, False),
    ("what's on the counter", "demo", "query", None, False),
    ("move the yogurt to the counter", "demo", "put", "(on Yogurt27 CounterTop80)", False),
    ("is the dishwasher open", "demo", "query", None, False),
    ("what's in the top drawer", "demo", "query", None, False),
    ("can you put the butter on the kitchen table", "demo", "put",
     "(on Butter26 KitchenTable100)", False),
    ("sing me a song", "demo", None, None, True),
    ("bring me the the", "demo", None, None, True),
    ("bring me what is in the bottom drawer", "demo", "bring", "bring Saucer65", False),
    ("recycle both bottles", "recycling", "dispose",
     "(and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))", False),
    ("how heavy is the pouch", "recycling", "weigh", "(holding Pouch1)", False),
    ("don't throw away the pouch", "recycling", "none", None, False),
    ("throw away the can on the left table", "recycling", "dispose", "(in Can1 CanBin1)", False),
    ("how many cans are there", "recycling", "count", None, False),
]

HELD_OUT_15 = [
    ("get me the remote control from the coffee table", "demo", "bring",
     "bring RemoteControl113", False),
    ("could you please put the yogurt on the counter", "demo", "put",
     "(on Yogurt27 CounterTop80)", False),
    ("where's the saucer", "demo", "find", "find Saucer65", False),
    ("put the fork from the counter in the top drawer", "demo", "put",
     "(in DinnerFork83 Drawer50)", False),
    ("how many cups are in the wall cupboard", "demo", "count", None, False),
    ("is the fridge closed", "demo", "query", None, False),
    ("I'd love some cereal", "demo", "bring", "bring BreakfastCereal45", False),
    ("take the butter out of the fridge and put it on the kitchen table", "demo", "put",
     "(on Butter26 KitchenTable100)", False),
    ("what is in the oven", "demo", "query", None, False),
    ("is there a fork in the top drawer", "demo", "query", None, False),
    ("place the milk in the refrigerator", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("don't move the books", "demo", "none", None, False),
    ("count the plates", "demo", "count", None, False),
    ("move the remote to the sofa", "demo", "put", "(on RemoteControl113 Sofa110)", False),
    ("put the cup from the tall drawer on the counter", "demo", "put",
     "(on Cup67 CounterTop80)", False),
    ("please hand me the yogurt", "demo", "bring", "bring Yogurt27", False),
    ("what do you see on the coffee table", "demo", "query", None, False),
    ("would you mind fetching the cheese", "demo", "bring", "bring Cheese25", False),
    ("put the book from the sofa on the coffee table", "demo", "put",
     "(on Book111 CoffeeTable112)", False),
    ("asdf qwerty", "demo", None, None, True),
    ("recycle the bottles", "recycling", "dispose",
     "(and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))", False),
    ("how much does the pouch weigh", "recycling", "weigh", "(holding Pouch1)", False),
    ("throw away the can on the right table", "recycling", "dispose", "(in Can2 CanBin1)",
     False),
    ("where is the mug", "recycling", "find", "find Mug1", False),
    ("keep the mug where it is", "recycling", "none", None, False),
]

HELD_OUT_16 = [
    ("could you grab me the butter", "demo", "bring", "bring Butter26", False),
    ("put the saucer in the cupboard", "demo", "put", "(in Saucer65 Cupboard40)", False),
    ("where did I leave the remote", "demo", "find", "find RemoteControl113", False),
    ("fetch the fork from the drawer", "demo", "bring", "bring DinnerFork54", False),
    ("how many books are on the shelf", "demo", "count", None, False),
    ("is the dishwasher open", "demo", "query", None, False),
    ("put the plate from the table into the dishwasher", "demo", "put",
     "(in DinnerPlate102 Dishwasher30)", False),
    ("I want the cheese", "demo", "bring", "bring Cheese25", False),
    ("can you put the milk back in the fridge", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("what's in the top drawer", "demo", "query", None, False),
    ("don't touch the cereal", "demo", "none", None, False),
    ("count the forks", "demo", "count", None, False),
    ("please throw the can from the left table away", "recycling", "dispose",
     "(in Can1 CanBin1)", False),
    ("how heavy is the mug", "recycling", "weigh", "(holding Mug1)", False),
    ("get rid of the bottle on the left table", "recycling", "dispose",
     "(in Bottle1 BottleBin1)", False),
    ("where does the cheese belong", "demo", "query", None, False),
    ("put the remote control on the sofa", "demo", "put", "(on RemoteControl113 Sofa110)",
     False),
    ("is the yogurt in the fridge", "demo", "query", None, False),
    ("qwop zxcv", "demo", None, None, True),
    ("bring the milk to me", "demo", "bring", "bring CowsMilk-Product101", False),
    ("move the cereal to the kitchen table", "demo", "put",
     "(on BreakfastCereal45 KitchenTable100)", False),
    ("what is on the sofa", "demo", "query", None, False),
    ("dispose of the pouch", "recycling", "dispose", "(in Pouch1 CanBin1)", False),
    ("put the fork in the cutlery drawer", "demo", "put", "(in DinnerFork83 Drawer50)",
     False),
    ("leave the cheese in the fridge", "demo", "put", "(in Cheese25 Refrigerator20)", False),
]

#: Written 2026-12-25 (ninth session) before its first run; harder forms on purpose
#: (slips, comparisons, indirect questions, sequences).
HELD_OUT_17 = [
    ("could you brnig me the butter please", "demo", "bring", "bring Butter26", False),
    ("the yogurt, please", "demo", "bring", "bring Yogurt27", False),
    ("I was wondering where the remote is", "demo", "find", "find RemoteControl113", False),
    ("which is closer to the fridge, the milk or the cereal", "demo", "query", None, False),
    ("is the book on the sofa or the remote closer to the coffee table", "demo", "query",
     None, False),
    ("put the saucer in the wall cupboard and then bring me the cheese", "demo", "put",
     "(then (in Saucer65 Cupboard90) (bring Cheese25))", False),
    ("how many books are on the shelf and the sofa in total", "demo", "count", None, False),
    ("is the fridge switched on", "demo", "query", None, False),
    ("get me something to eat with", "demo", "bring", "bring DinnerFork83", False),
    ("set the kitchen table for breakfast", "demo", "put", "(on Cup46 KitchenTable100)",
     False),
    ("plz put the milk in the fridge", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("polish the table", "demo", None, None, True),
    ("tell me which drawer the saucer is in", "demo", "query", None, False),
    ("put the fork on the right", "demo", None, None, True),
    ("recycle every can but one", "recycling", "dispose", "(in Can1 CanBin1)", False),
    ("thorw the pouch in the bin", "recycling", "dispose", "(in Pouch1 CanBin1)", False),
    ("which is heavier, the mug or the pouch", "recycling", "query", None, False),
    ("what is on the right table? throw the bottle away", "recycling", "query",
     "(in Bottle2 BottleBin1)", False),
    ("I wonder which bin the pouch goes in", "recycling", "query", None, False),
    ("bring me the mug and the can from the right table", "recycling", "bring",
     "(then (bring Mug1) (bring Can2))", False),
    ("put the book on the shelf with the other books", "demo", "put",
     "(in Book111 Shelf115)", False),
    ("count the cups in the cupboards and the dishwasher", "demo", "count", None, False),
    ("where are the forks kept", "demo", "query", None, False),
    ("don't recycle the mug", "recycling", "none", None, False),
    ("a fork and a plate please", "demo", "bring", "(then (bring DinnerFork83) "
     "(bring DinnerPlate102))", False),
]

HELD_OUT_18 = [
    ("fetch the yoghurt from the fridge", "demo", "bring", "bring Yogurt27", False),
    ("would you mind putting the cheese on the kitchen table", "demo", "put",
     "(on Cheese25 KitchenTable100)", False),
    ("where might I find the cereal", "demo", "find", "find BreakfastCereal45", False),
    ("put the milk back in the fridge", "demo", "put",
     "(in CowsMilk-Product101 Refrigerator20)", False),
    ("please put the saucer away", "demo", "put-away", None, False),
    ("throw the right can away", "recycling", "dispose", "(in Can2 CanBin1)", False),
    ("recycle the bottle on the left table and the can on the right table", "recycling",
     "dispose", "(and (in Bottle1 BottleBin1) (in Can2 CanBin1))", False),
    ("how many bottles are there", "recycling", "count", None, False),
    ("is there any milk in the fridge", "demo", "query", None, False),
    ("bring me the book that is on the sofa", "demo", "bring", "bring Book111", False),
    ("put the fork from the counter in the cutlery drawer", "demo", "put",
     "(in DinnerFork83 Drawer50)", False),
    ("take the cup off the coffee table and put it in the dishwasher", "demo", "put",
     "(in Cup114 Dishwasher30)", False),
    ("don't throw away the pouch", "recycling", "none", None, False),
    ("throw away all the cans except the one on the left table", "recycling", "dispose",
     "(in Can2 CanBin1)", False),
    ("can you tell me what is in the wall cupboard", "demo", "query", None, False),
    ("I'm thirsty, get me some milk", "demo", "bring", "bring CowsMilk-Product101", False),
    ("dispose of the pouch", "recycling", "dispose", "(in Pouch1 CanBin1)", False),
    ("bring me the remote from the coffe table", "demo", None, None, True),
    ("could you put the butter on the counter", "demo", "put", "(on Butter26 CounterTop80)",
     False),
    ("are there any plates on the kitchen table", "demo", "query", None, False),
    ("recycle teh bottles", "recycling", "dispose",
     "(and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))", False),
    ("put the book on the bookshelf", "demo", "put", "(in Book111 Shelf115)", False),
    ("bring the yogurt and the cheese to me", "demo", "bring",
     "(then (bring Yogurt27) (bring Cheese25))", False),
    ("sing me a song", "demo", None, None, True),
    ("put the mug on the left table", "recycling", "put", "(on Mug1 TableA)", False),
]

#: Each held-out set with its label in the results (its first score in it).
HELD_OUT_SETS = [
    ("held-out paraphrases", HELD_OUT),
    ("second held-out set (written 2026-12-19, scored before any change for it)",
     HELD_OUT_2),
    ("third held-out set (written 2026-12-22; 30/30 when first run)", HELD_OUT_3),
    ("fourth held-out set (written 2026-12-22, shapes the corpus lacks; first run 17/20 "
     "intent, 16/20 with goal)", HELD_OUT_4),
    ("fifth held-out set (written 2026-12-22, everyday shapes; first run 25/27 intent and "
     "goal)", HELD_OUT_5),
    ("sixth held-out set (written 2026-12-22 after that stop's changes; first run 21/22 "
     "intent and goal)", HELD_OUT_6),
    ("seventh held-out set (written 2026-12-23; first run 20/25 intent and goal)",
     HELD_OUT_7),
    ("eighth held-out set (written 2026-12-24; first run 26/26 intent and goal)",
     HELD_OUT_8),
    ("ninth held-out set (written 2026-12-24; first run 26/26 intent, 24/26 with goal, "
     "one of the two misses the set's own error, corrected)", HELD_OUT_9),
    ("tenth held-out set (written 2026-12-24; first run 24/26 intent, 21/26 with goal: 3 "
     "misses the set's own errors, corrected; 'are the drawers all closed' and 'bring me "
     "the remote and then the book from the sofa' fixed after)", HELD_OUT_10),
    ("eleventh held-out set (written 2026-12-24, third session, before any change in it; "
     "first run 26/26 intent and goal)", HELD_OUT_11),
    ("twelfth held-out set (written 2026-12-24, fourth session, before any change in it)",
     HELD_OUT_12),
    ("thirteenth held-out set (written 2026-12-24, fifth session, before any change in it; "
     "first run 21/24 intent and goal)", HELD_OUT_13),
    ("fourteenth held-out set (written 2026-12-24, sixth session, before any change in it; "
     "first run 23/25 intent and goal)", HELD_OUT_14),
    ("fifteenth held-out set (written 2026-12-25, seventh session, before any change in it; "
     "first run 23/25 intent and goal)", HELD_OUT_15),
    ("sixteenth held-out set (written 2026-12-25, eighth session, before its first run; "
     "first run 25/25 intent and goal)", HELD_OUT_16),
    ("seventeenth held-out set (written 2026-12-25, ninth session, before its first run; "
     "first run 24/25 intent and goal)", HELD_OUT_17),
    ("eighteenth held-out set (written 2026-12-25, tenth session, before its first run; "
     "first run 24/25 intent, 23/25 with goal; 'where might I find the cereal' and 'throw "
     "the right can away' fixed after)", HELD_OUT_18),
]

def _maps(tmp: Path) -> dict[str, str]:
    data = yaml.safe_load(CORPUS.read_text("utf-8"))
    files = {"demo": "demo"}
    for name, text in data["maps"].items():
        path = tmp / f"{name}.yaml"
        path.write_text(text, encoding="utf-8")
        files[name] = str(path)
    data_dir = ROOT.parent / "shared" / "data"
    for name, paths in data.get("shared_maps", {}).items():
        if all((data_dir / p).is_file() for p in paths):
            files[name] = [str(data_dir / p) for p in paths]
    return files


def _held_out(session: Session, files: dict, items: list) -> list[tuple]:
    """Each paraphrase's (text, intent right, intent and goal right, what came out)."""
    held = []
    for text, name, intent, goal, bad in items:
        try:
            data = session.answer(text, _map_list(files, name))
        except AskError:
            data = None
        came_out = "refused" if data is None else f"{data['intent']} {data['goal']}"
        if bad:
            held.append((text, data is None, data is None, came_out))
            continue
        got_intent = data is not None and data["intent"] == intent
        # an expected goal of None is checked too: the request must give no goal
        got_goal = data is not None and data["goal"] == goal
        held.append((text, got_intent, got_intent and got_goal, came_out))
    return held


def _held_lines(held: list[tuple]) -> list[str]:
    return [f"- {'ok' if h[2] else 'WRONG'}: \"{h[0]}\" -> "
            f"{h[3] if len(h[3]) <= 90 else h[3][:87] + '...'}" for h in held]


def _map_list(files: dict, name: str) -> list[str] | None:
    """The --map list of a corpus map name (None when its data is not present)."""
    if name not in files:
        return None
    return files[name] if isinstance(files[name], list) else [files[name]]


def _goal(text: str | None) -> str | None:
    return " ".join(text.split()) if text else None


def _entry_ok(entry: dict, data: dict | None) -> bool:
    """Every expectation of a corpus entry (as tests/language/test_ask.py checks them)."""
    if entry.get("error"):
        return data is None
    if data is None:
        return False
    checks = [data["intent"] == entry["intent"] if "intent" in entry else True,
              data["status"] == entry["status"] if "status" in entry else True,
              data["goal"] == _goal(entry["goal"]) if "goal" in entry else True,
              data["goal"] in entry["goal_one_of"] if "goal_one_of" in entry else True]
    for expected, got in zip(entry.get("objects", []), data["objects"], strict=False):
        if "individual" in expected:
            checks.append(bool(got["individual"])
                          and local_name(got["individual"]) == expected["individual"])
        if "class" in expected:
            checks.append(bool(got["class"]) and short(got["class"]) == expected["class"])
    if "except" in entry:
        checks.append(sorted(local_name(e["individual"]) for e in data["except"]
                             if e["individual"]) == sorted(entry["except"]))
    if "steps" in entry:
        checks.append([s["intent"] for s in data["steps"]] == entry["steps"])
    for key, value in (entry.get("query") or {}).items():
        checks.append((data["query"] or {}).get(key) == value)
    checks += [words in data["answer"] for words in entry.get("answer", [])]
    return all(checks)


def _quantiles(values: list[float]) -> tuple[float, float, float]:
    ordered = sorted(values)
    p95 = ordered[min(len(ordered) - 1, int(round(0.95 * (len(ordered) - 1))))]
    return statistics.median(ordered), p95, ordered[-1]


def _stepwise_against_whole(texts: list[str]) -> tuple[list[float], list[float]]:
    """Milliseconds of the Earley parse per readable request, step by step and whole."""
    stepwise, whole = [], []
    for text in texts:
        try:
            kinds = tuple(kind for kind, _ in lex(text))
            readings(kinds, whole=True)
        except Exception:  # noqa: BLE001 - a request the lexer or the grammar refuses
            continue
        best = {True: math.inf, False: math.inf}
        for _ in range(3):
            for as_whole in (True, False):
                forget_parses()
                began = time.perf_counter()
                if as_whole:
                    readings(kinds, whole=True)
                else:
                    try:
                        for part in cut(lex(text)):
                            readings(tuple(kind for kind, _ in part))
                    except LarkError:  # as request_grammar.parse does: the whole at once
                        readings(kinds, whole=True)
                best[as_whole] = min(best[as_whole], time.perf_counter() - began)
        whole.append(best[True] * 1000)
        stepwise.append(best[False] * 1000)
    return stepwise, whole


def main() -> int:
    with tempfile.TemporaryDirectory() as folder:
        files = _maps(Path(folder))
        corpus = [e for e in yaml.safe_load(CORPUS.read_text("utf-8"))["requests"]
                  if _map_list(files, e.get("map", "demo")) is not None]
        session = Session(argparse.Namespace(start=None, seed=0, knowrob_owl=None), freeze=True)
        startup = {}
        for name in files:
            began = time.perf_counter()
            session.home(_map_list(files, name))
            startup[name] = time.perf_counter() - began
        parse_ground, whole, searches, warm_parse = [], [], [], []
        slowest: dict[str, float] = {}
        best_parse_ground: dict[str, float] = {}  # each request's fastest pass
        results = []
        for entry in corpus:
            maps = _map_list(files, entry.get("map", "demo"))
            _, interpreter = session.home(maps)
            for _ in range(PASSES):
                interpreter.forget_phrases()
                forget_parses()
                timing = interpreter.interpret(entry["text"]).timing
                parse_ground.append(timing["parse_ms"] + timing["ground_ms"])
                best_parse_ground[entry["text"]] = min(
                    best_parse_ground.get(entry["text"], math.inf), parse_ground[-1])
                whole.append(timing["total_ms"])
                slowest[entry["text"]] = max(slowest.get(entry["text"], 0.0),
                                             timing["total_ms"])
            interpreter.forget_phrases()
            began = time.perf_counter()
            try:
                data = session.answer(entry["text"], maps)
            except AskError:
                data = None
            if data is not None and data["search"]:
                searches.append((time.perf_counter() - began) * 1000 - data["timing"][
                    "total_ms"])
            results.append((entry, data))
        for timed in (False, True):  # each shape's parse kept, as in a long batch
            for entry in corpus:
                began = time.perf_counter()
                try:
                    parse(entry["text"])
                except NotUnderstood:
                    pass
                if timed:
                    warm_parse.append((time.perf_counter() - began) * 1000)
        stepwise_ms, whole_ms = _stepwise_against_whole([e["text"] for e in corpus])
        held = [(label, _held_out(session, files, items)) for label, items in HELD_OUT_SETS]

    with_intent = [(e, d) for e, d in results if "intent" in e and not e.get("error")]
    with_goal = [(e, d) for e, d in results if "goal" in e or "goal_one_of" in e]
    errors = [(e, d) for e, d in results if e.get("error")]
    intent_ok = sum(d is not None and d["intent"] == e["intent"] for e, d in with_intent)
    goal_ok = sum(d is not None and (d["goal"] == _goal(e["goal"]) if "goal" in e
                                     else d["goal"] in e["goal_one_of"]) for e, d in with_goal)
    refused = sum(d is None for _, d in errors)
    entries_ok = sum(_entry_ok(e, d) for e, d in results)
    pg, tot, wp = _quantiles(parse_ground), _quantiles(whole), _quantiles(warm_parse)
    load = ", ".join(f"{v:.1f}" for v in os.getloadavg())
    lines = [machine_line(), "", "Command: `.venv/bin/python bench/bench_ask.py` (load "
             f"average at the end: {load}; the machine is shared).", "",
             f"Corpus: tests/language/ask_corpus.yaml, {len(corpus)} requests (demo home, "
             "the corpus's recycling station, the CCRL2 KnowRob map with its objects from "
             "../shared/data). It was written together with the grammar, "
             "so its accuracy measures regressions, not how well unseen wording is "
             "understood; the held-out paraphrases below do that, a little.", "",
             "| measure | result |", "|---|---|",
             f"| intent correct | {intent_ok}/{len(with_intent)} |",
             f"| goal exactly as expected | {goal_ok}/{len(with_goal)} |",
             f"| bad input refused (exit 2) | {refused}/{len(errors)} |",
             f"| every expectation of the entry met | {entries_ok}/{len(corpus)} |",
             *[row for label, results in held for row in (
                 f"| {label}: intent | {sum(h[1] for h in results)}/{len(results)} |",
                 f"| {label.split(' (')[0]}: intent and goal | "
                 f"{sum(h[2] for h in results)}/{len(results)} |")], "",
             f"Time per request after start-up ({len(corpus)} requests x {PASSES} passes, "
             "phrase and parse caches emptied before each):", "",
             "| stage | median | p95 | max |", "|---|---|---|---|",
             f"| parse + ground noun phrases | {pg[0]:.1f} ms | {pg[1]:.1f} ms | "
             f"{pg[2]:.1f} ms |",
             f"| whole interpretation (goal or answer included) | {tot[0]:.1f} ms | "
             f"{tot[1]:.1f} ms | {tot[2]:.1f} ms |",
             f"| parse alone, a shape parsed before (as in a long batch) | {wp[0]:.2f} ms "
             f"| {wp[1]:.2f} ms | {wp[2]:.2f} ms |"]
    baseline = ["", "Same run, the baseline: each request parsed whole from the grammar's start "
              "rule against step by step from the rules each step can begin with (the "
              "Earley parse alone, parse cache emptied, best of 3 per request): total "
              f"{sum(whole_ms):.0f} ms against {sum(stepwise_ms):.0f} ms (ratio "
              f"{sum(stepwise_ms) / sum(whole_ms):.2f}); slowest request {max(whole_ms):.1f} "
              f"ms against {max(stepwise_ms):.1f} ms."]
    top = sorted(slowest.items(), key=lambda item: -item[1])[:3]
    top_pg = sorted(best_parse_ground.items(), key=lambda item: -item[1])[:3]
    over = sum(ms > PARSE_GROUND_TARGET_MS for ms in best_parse_ground.values())
    after_table = ["", f"Parse + ground, each request's fastest of its {PASSES} passes (the "
                   "max above also holds the machine's pauses): "
                   f"{over} of {len(best_parse_ground)} over {PARSE_GROUND_TARGET_MS:.0f} ms; "
                   "slowest " + "; ".join(f'"{text}" {ms:.1f} ms' for text, ms in top_pg)
                   + ".", "", "Slowest whole interpretations (beyond parsing and grounding they "
                   "build the goal: a tidy goal judges every object of the room): "
                   + "; ".join(f'"{text}" {ms:.1f} ms' for text, ms in top) + "."]
    if searches:
        sm = _quantiles(searches)
        lines.append(f"| search plan (planning.search, {len(searches)} requests; the first of "
                     "a home builds its search space) | "
                     f"{sm[0]:.0f} ms | {sm[1]:.0f} ms | {sm[2]:.0f} ms |")
    lines += baseline + after_table
    lines += ["", "Start-up (load the home, lexicon, WordNet anchors, storage places of "
              "each kind of object, parser): " + ", ".join(
                  f"{name} {seconds:.2f} s" for name, seconds in startup.items())
              + " (the first home also builds the parser and reads WordNet)."]
    for label, results in held:
        lines += ["", f"{capital(label.split(' (')[0])} (what came out):", ""]
        lines += _held_lines(results)
    body = "\n".join(lines)
    write_section("Requests (homekb ask)", body)
    print(body)
    return 0


if __name__ == "__main__":
    sys.exit(main())
