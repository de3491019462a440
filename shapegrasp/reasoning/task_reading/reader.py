"""Read a task: its intent, who takes which part, what to keep off, and attributes.

Roles of a part named in a clause (``Clause``: who acts in it, see :mod:`.clauses`):

* held by the clause's agent: after "by", "at", "round", "around", "using", "holding",
  "gripping", "grasping", "on", "from", "via" ("hold the mug by its body"), or as the direct
  object of a verb of holding or using ("grab the neck");
* given to the receiver: "<part> first", "with the <part> pointing/facing/towards ...",
  "<part> towards me", "leave/keep the <part> free" (in a hand-over);
* kept off: within a negation ("not", "don't", "never", "no") or after "without", "avoid",
  "except", "other than", "rather than", "instead of", "apart from", "away from", "clear of",
  "off" ("keep your fingers off the hot body", "by anything but the lid");
* after a negated clause, a clause joined by "but", "instead", "rather" holds the part the
  robot takes instead ("not by the handle but by the head").

A part the receiver holds ("so that they can take it by the handle", "I'll hold it by the
handle") is the receiver's; a receiver who will use, pour, cut, ... with it takes the part
made for a hand. A receiver who opens or works on the object while the robot holds it
("hold the jar while I unscrew the lid") makes the task "steady".
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from .clauses import DETERMINERS, Clause, parse_clause, split_clauses
from .lexicon import VerbClass, VerbClasses
from .vocabulary import PartVocabulary, normalise

INTENTS = ("handover", "use", "pickup", "steady", "open", "place", "clean")
STRUCTURAL = ("handover", "place", "open", "steady")  # intents that override a category's task phrases
GRIP_PREPS = ("by", "at", "round", "around", "using", "holding", "gripping", "grasping", "on", "from", "via")
NEGATORS = ("not", "don't", "dont", "never", "no", "without", "avoid", "avoiding", "except", "excluding",
            "other than", "rather than", "instead of", "apart from", "away from", "clear of", "off", "nor")
RECEIVER_AFTER = ("first", "pointing", "facing", "towards", "toward", "free")
HOLD_INTENTS = ("pickup", "use", "steady", "clean")
OPEN_VERBS = ("open", "unscrew", "take off", "remove", "undo", "uncap", "uncork", "uncover", "twist off",
              "pull off", "lift off", "pop off", "fill", "refill", "fit", "empty")


@dataclass
class TaskReading:
    """What a task asks of the robot's grasp (the reader's output)."""

    kind: str | None  # one of INTENTS, or None: the task could not be placed
    robot_parts: list[str] = field(default_factory=list)
    receiver_parts: list[str] = field(default_factory=list)
    receiver_uses: bool = False
    avoid_parts: list[str] = field(default_factory=list)
    opens: list[str] = field(default_factory=list)
    hot: bool = False
    attributes: list[str] = field(default_factory=list)
    verbs: list[VerbClass] = field(default_factory=list)
    decisions: list[str] = field(default_factory=list)  # each decision, for the transcript

    @property
    def placed(self) -> bool:
        return self.kind is not None

    @property
    def evidence(self) -> list[str]:
        return self.decisions


class TaskReader:
    """Reads tasks with a part vocabulary and the language lists of the offline knowledge."""

    def __init__(self, vocab: PartVocabulary, language: dict[str, Any], task_types: dict[str, list[str]]):
        self.vocab = vocab
        self.lang = {k: [normalise(w) for w in v] for k, v in language.items()
                     if k not in ("handover_patterns", "intent_verbs")}
        self.handover_patterns = list(language.get("handover_patterns", []))
        seeds: dict[str, list[str]] = {}
        for source in (language.get("intent_verbs") or {}, task_types):
            for intent, verbs in source.items():
                seeds.setdefault(intent, []).extend(verbs)
        self.verbs = VerbClasses(seeds)

    def read(self, task: str) -> TaskReading:
        t = normalise(task)
        r = TaskReading(kind=None)
        self._attributes(t, r)
        clauses: list[Clause] = []
        for c in split_clauses(t):
            clauses.append(parse_clause(c, self.verbs, clauses[-1] if clauses else None))
        robot_intent = self._intent(clauses, t, r)
        for i, c in enumerate(clauses):
            self._roles(c, clauses[i - 1] if i else None, r, handover=robot_intent == "handover")
        self._receiver(clauses, r, robot_intent)
        if r.receiver_parts and r.kind in (None, "pickup"):
            r.decisions.append("the receiver takes a part of it -> handover")
            r.kind = "handover"
        r.receiver_parts = _unique(r.receiver_parts) if r.kind == "handover" else []
        r.robot_parts = [p for p in _unique(r.robot_parts) if p not in r.receiver_parts]
        r.avoid_parts = [p for p in _unique(r.avoid_parts) if p not in r.robot_parts]
        for what, parts in (("robot holds", r.robot_parts), ("receiver takes", r.receiver_parts)):
            if parts:
                r.decisions.append(f"{what}: {', '.join(parts)}")
        if r.kind is None:
            r.decisions.append(f"not placed: no verb or phrase in {task!r} says what to do with the object")
        return r

    # ---- intent -------------------------------------------------------------------------
    def _intent(self, clauses: list[Clause], t: str, r: TaskReading) -> str | None:
        robot = [c for c in clauses if c.agent == "robot" and c.verb and not c.negated]
        found: str | None = None
        for c in robot:
            vc = self.verbs.classify(c.verb)
            if c.subject_is_object and vc.intent == "pickup" and re.search(
                    r"\b(?:back|away|in|into|on|onto|inside)\b", c.text):
                vc = VerbClass(vc.verb, "place", f"the object moves to a place ({vc.how})")
            r.verbs.append(vc)
            if vc.intent is not None:
                r.decisions.append(f"verb '{c.verb}' -> {vc.intent} ({vc.how})")
                found = found or vc.intent
            else:
                r.decisions.append(f"verb '{c.verb}': not a verb of any task intent")
            obj = _direct_object(c, self.vocab)
            if vc.intent in ("pickup", "open", "use", None) and obj in self.lang.get("covers", []) \
                    and not _has_prep_before(c, obj, self.vocab):
                r.decisions.append(f"the {obj} is what the verb acts on -> open")
                found = "open" if found in (None, vc.intent, "pickup") else found
                r.opens.append(obj)
        if any(re.search(p, t) for p in self.handover_patterns) and found != "handover":
            r.decisions.append("a person asks for it, or it goes to a person -> handover")
            found = "handover"
        if found in HOLD_INTENTS and re.search(r"\b(?:steady|still|in place)\b", t):
            r.decisions.append("held steady or still -> steady")
            found = "steady"
        robot_text = " ".join(c.text for c in clauses if c.agent != "receiver")
        phrase = next((w for w in self.lang.get("open", []) if re.search(rf"\b{re.escape(w)}\b", robot_text)), None)
        if phrase and found not in ("handover", "steady", "open"):
            r.decisions.append(f"'{phrase}' -> open")
            found = "open"
        if found == "open":
            by_verb = [cover for v, cover in (("uncap", "cap"), ("uncork", "cork"), ("uncover", "lid"))
                       if any(vc.verb == v for vc in r.verbs)]
            covers = [p for p in self.vocab.parts_in(t) if p in self.lang.get("covers", [])]
            r.opens = _unique(r.opens + covers + by_verb) or ["lid"]
            r.decisions.append(f"takes the {r.opens[0]} off")
        r.kind = found
        return found

    def _attributes(self, t: str, r: TaskReading) -> None:
        for attr, key in (("hot", "hot"), ("sharp", "sharp_words"), ("fragile", "fragile_words")):
            hit = next((w for w in self.lang.get(key, []) if re.search(rf"\b{re.escape(w)}\b", t)), None)
            if hit:
                r.attributes.append(attr)
                r.decisions.append(f"attribute: {attr} ('{hit}')")
        r.hot = "hot" in r.attributes

    # ---- roles --------------------------------------------------------------------------
    def _roles(self, c: Clause, prev: Clause | None, r: TaskReading, *, handover: bool) -> None:
        text = c.text
        instead = prev is not None and prev.negated and c.link in ("but", ",") and not c.negated
        for pos, phrase, part in self.vocab.find(text):
            i = text[:pos].count(" ")  # the mention's first token
            if c.verb_index is not None and i == c.verb_index:
                continue  # "grip the mug": the verb, not a part
            before = c.tokens[:i]
            after = c.tokens[i + len(phrase.split()):]
            window = " ".join(before[-6:])
            neg = c.negated or any(re.search(rf"\b{re.escape(n)}\b", window) for n in NEGATORS
                                   if n != "off" or not _opens_off(c, self.verbs))
            if neg:
                r.avoid_parts.append(part)
                r.decisions.append(f"keep off: {part} ('{' '.join((before[-3:] + [phrase]))}')")
                continue
            if after[:1] and after[0] in RECEIVER_AFTER or after[:2] in (["to", "me"], ["to", "him"],
                                                                         ["to", "her"], ["to", "them"]):
                if after[0] == "free" and not handover:
                    r.avoid_parts.append(part)
                    continue
                if handover or c.agent == "receiver":
                    r.receiver_parts.append(part)
                    continue
            gripped = _held(before) or (c.verb_index is not None and _only_determiners(c.tokens[c.verb_index + 1:i])
                                        and self.verbs.classify(c.verb or "").intent in HOLD_INTENTS + ("open",))
            if not gripped and not instead:
                continue
            if part in r.opens or (c.verb and self.verbs.classify(c.verb).intent == "open"
                                   and part in self.lang.get("covers", [])):
                continue  # "take the lid off": what is opened, not where it is held
            if c.agent == "receiver":
                r.receiver_parts.append(part)
            else:
                r.robot_parts.append(part)

    def _receiver(self, clauses: list[Clause], r: TaskReading, robot_intent: str | None) -> None:
        for c in clauses:
            if c.agent != "receiver" or not c.verb or c.negated:
                continue
            vc = self.verbs.classify(c.verb)
            opens = c.verb in OPEN_VERBS or vc.intent == "open"
            if opens and robot_intent in (None,) + HOLD_INTENTS:
                r.kind = "steady"
                r.opens = self.vocab.parts_in(c.text) or ["lid"]
                r.decisions.append(f"the person works on it ('{c.text}') while the robot holds it -> steady")
            elif r.kind == "handover" and vc.intent == "use" and not r.receiver_parts:
                r.receiver_uses = True
                r.decisions.append(f"the receiver will {c.verb} with it -> takes the part made for a hand")
        if r.kind == "handover" and not r.receiver_parts and re.search(
                r"\b(?:ready to use|straight away|right away|start \w+ing)\b", " ".join(c.text for c in clauses)):
            r.receiver_uses = True
            r.decisions.append("the receiver will use it straight away -> takes the part made for a hand")


def _held(before: list[str]) -> bool:
    """A grip preposition among the few words before a part (only determiners/adjectives between)."""
    for k in range(len(before) - 1, max(-1, len(before) - 5), -1):
        if before[k] in GRIP_PREPS:
            return True
        if before[k] in (",",):
            return False
    return False


def _only_determiners(tokens: list[str]) -> bool:
    return all(t in DETERMINERS for t in tokens)


def _direct_object(c: Clause, vocab: PartVocabulary) -> str | None:
    """The part the clause's verb acts on: named within the verb's next three words, with no
    preposition before it ("lift the heavy cover off")."""
    if c.verb_index is None:
        return None
    rest = c.tokens[c.verb_index + 1:c.verb_index + 5]
    for pos, _, name in vocab.find(" ".join(rest)):
        before = " ".join(rest)[:pos].split()
        if not any(w in GRIP_PREPS or w in ("to", "with", "for", "of", "in", "into") for w in before):
            return name
        break
    return None


def _has_prep_before(c: Clause, part: str, vocab: PartVocabulary) -> bool:
    for pos, _, name in vocab.find(c.text):
        if name == part:
            return _held(c.tokens[:c.text[:pos].count(" ")])
    return False


def _opens_off(c: Clause, verbs: VerbClasses) -> bool:
    """"take off the lid": this "off" is the verb's particle, not "keep off"."""
    return bool(c.verb) and c.verb.endswith(" off") and verbs.classify(c.verb).intent == "open"


def _unique(xs: list[str]) -> list[str]:
    return list(dict.fromkeys(xs))
