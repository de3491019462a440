"""The task reader: what an ordinary English task request asks of a robot's grasp.

``TaskReader(vocab, language, task_types).read(task)`` gives a :class:`TaskReading`: the
intent, the parts the robot is to hold, the parts a receiver takes, the parts to keep off,
covers the task takes off, attributes (hot, sharp, fragile), and every decision in words
for the transcript ("verb 'proffer' -> handover (WordNet: ...)", "receiver takes: handle").
A task none of whose verbs or phrases names an intent is not placed (``kind`` is None) and
says so.

The grammar, by layer:

* words (:mod:`.lexicon`): lemmas from LemmInflect; verbs grouped by intent from seed verbs
  through WordNet 3.0 (synonyms and hypernyms), so a verb no list names still finds its intent;
* clauses (:mod:`.clauses`): clause breaks and connectives, who acts in each clause (robot,
  receiver) and its verb, negated clauses;
* roles (:mod:`.reader`): the part each clause's agent holds, the part the receiver takes,
  the parts to keep off (negation and exclusion), and how the clauses combine into one intent.

Intents: handover, use, pickup, steady, open, place, clean (README, "The task reader").
"""
from __future__ import annotations

from .lexicon import VerbClass, VerbClasses
from .reader import INTENTS, TaskReader, TaskReading
from .vocabulary import PartVocabulary, normalise

__all__ = ["INTENTS", "PartVocabulary", "TaskReader", "TaskReading", "VerbClass", "VerbClasses", "normalise"]
