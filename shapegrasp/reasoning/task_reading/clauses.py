"""A task's clauses, each with who acts in it (the robot or the receiver) and its verb.

A clause ends at a clause break (, ; : . ? !) or before a connective ("and", "but", "so
(that)", "then", "while", "because", "when", "before", "after", "once", "until", "or"),
which is kept as the clause's ``link``. Exclusions are read as one word first ("anything
but the lid", "all but", "everything except" -> "except"), so their "but" ends no clause.

Who acts:
* the receiver: a person as subject ("I", "he", "she", "they", "we", "someone", "the
  person", "my friend", ...), with or without a modal ("I'll", "so they can", "she wants
  to"), or "let me/him/her/them ...";
* the robot: an imperative ("hold ...", "please pass ...", "could you ...", "can you ...",
  "I need you to ..."), or "you" as subject;
* the object as the subject ("the knife goes back in the drawer", "the jug needs filling"):
  the request is the robot's, its verb the first inflected verb after the noun phrase;
* nobody: a clause with no verb first ("the coffee is hot", "handle first"); it takes the
  agent of the clause before it when it is joined to it ("..., not the handle", "and pour").

A negated clause ("don't grab the blade", "never by the lid") says what NOT to do: its verb
does not set the task's intent. The verb is lemmatised (held -> hold) and joined to a
particle among the next few words when the two make a verb ("pick it up" -> "pick up",
"take the lid off" -> "take off", "hand it over" -> "hand over").
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from .lexicon import VerbClasses, lemma

CONNECTIVES = ("and", "but", "so", "then", "while", "because", "when", "before", "after", "once", "until",
               "or", "whilst", "as soon as")
SUBJECTS = {"i", "he", "she", "they", "we", "someone", "somebody", "i'll", "he'll", "she'll", "they'll", "we'll",
            "i'd", "he'd", "she'd", "they'd", "we'd", "i'm", "he's", "she's", "they're", "we're", "i've"}
PERSON_NOUNS = {"person", "friend", "guest", "customer", "user", "receiver", "recipient", "colleague", "child",
                "kid", "mum", "mom", "dad", "partner", "boss", "client", "visitor", "chef", "cook", "lady", "man",
                "woman", "boy", "girl", "neighbour", "neighbor", "teacher", "doctor", "nurse", "helper"}
AUX = {"will", "can", "could", "may", "might", "should", "would", "must", "shall", "want", "wants", "need",
       "needs", "to", "like", "love", "going", "gonna", "is", "am", "are", "be", "able", "have", "has", "got",
       "just", "then", "also", "still", "then", "then", "first", "finally", "easily", "safely", "immediately"}
POLITE = {"please", "kindly", "now", "just", "carefully", "gently", "quickly", "also", "ok", "okay", "hey",
          "robot", "then", "first", "next", "finally", "right", "go", "ahead"}
ASKS = ("could you", "can you", "would you", "will you", "would you mind", "i need you to", "i want you to",
        "i'd like you to", "i would like you to", "you can", "you could", "you should", "you need to",
        "you must", "you")
NEGATIONS = ("don't", "dont", "do not", "never", "not", "no", "please don't", "please do not")
PARTICLES = ("up", "over", "off", "out", "down", "away", "back", "in", "on", "across", "around", "round")
DETERMINERS = {"it", "them", "the", "a", "an", "its", "this", "that", "these", "those", "my", "your", "his", "her",
               "their", "our", "me", "him", "us", "one"}
_EXCLUSIONS = [(r"\b(?:anything|everything|any part|all|whatever|any where|anywhere) (?:but|except|other than)\b",
                "except"), (r"\bbut not\b", "and not")]


@dataclass
class Clause:
    """One clause of a task (see the module docstring)."""

    tokens: list[str]
    link: str | None = None  # the connective before it ("so", "and", "while", ...), None for the first
    agent: str | None = None  # "robot" | "receiver" | None
    verb: str | None = None  # lemma, phrasal verbs joined ("pick up")
    verb_index: int | None = None  # where the verb is in ``tokens``
    negated: bool = False
    subject_is_object: bool = False  # "the knife goes back ...": the object itself is the subject

    @property
    def text(self) -> str:
        return " ".join(self.tokens)


def split_clauses(text: str) -> list[Clause]:
    """The clauses of a normalised task text."""
    for pat, repl in _EXCLUSIONS:
        text = re.sub(pat, repl, text)
    words = text.split()
    clauses: list[Clause] = []
    cur: list[str] = []
    link: str | None = None
    i = 0
    while i < len(words):
        w = words[i]
        if w == ",":
            if cur:
                clauses.append(Clause(cur, link))
            cur, link = [], ","
            i += 1
            continue
        conn = next((c for c in CONNECTIVES if words[i:i + len(c.split())] == c.split()), None)
        if conn is not None and cur:
            clauses.append(Clause(cur, link))
            cur, link = [], conn
            i += len(conn.split())
            if conn == "so" and i < len(words) and words[i] == "that":
                i += 1
            continue
        if conn is not None and not cur:
            link = conn if link in (None, ",") else link
            i += len(conn.split())
            if conn == "so" and i < len(words) and words[i] == "that":
                i += 1
            continue
        cur.append(w)
        i += 1
    if cur:
        clauses.append(Clause(cur, link))
    return clauses


def _strip(tokens: list[str], phrases) -> tuple[list[str], str | None]:
    for p in sorted(phrases, key=lambda s: -len(s.split())):
        n = len(p.split())
        if tokens[:n] == p.split():
            return tokens[n:], p
    return tokens, None


def parse_clause(clause: Clause, verbs: VerbClasses, previous: Clause | None) -> Clause:
    """Fill in the clause's agent, verb and negation."""
    toks = list(clause.tokens)
    start = 0
    while start < len(toks) and toks[start] in POLITE:
        start += 1
    rest, ask = _strip(toks[start:], ASKS)
    start = len(toks) - len(rest)
    agent = "robot" if ask else None
    if agent is None and rest:
        if rest[0] in SUBJECTS or (len(rest) > 1 and rest[0] in DETERMINERS and rest[1] in PERSON_NOUNS):
            agent = "receiver"
            start += 1 if rest[0] in SUBJECTS else 2
        elif rest[0] == "let" and len(rest) > 1 and rest[1] in ("me", "him", "her", "them", "us"):
            agent, start = "receiver", start + 2
    rest, neg = _strip(toks[start:], NEGATIONS)
    start = len(toks) - len(rest)
    while start < len(toks) and (toks[start] in AUX or toks[start] in POLITE or toks[start] == "'ll"):
        if agent is None and toks[start] in ("to",):
            break
        start += 1
    clause.negated = neg is not None
    if start < len(toks) and _is_verb(toks[start], verbs):
        clause.verb_index = start
        clause.verb = _phrasal(toks, start, verbs)
        if agent is None:
            agent = "robot"  # an imperative
    if agent is None and clause.verb is None and start < len(toks) and toks[start] in DETERMINERS:
        _object_as_subject(clause, toks, start, verbs)
        agent = "robot" if clause.verb else None
    if agent is None and previous is not None and clause.link in (",", "and", "but", "or", "then"):
        agent = previous.agent  # "..., not the handle", "and pour it"
    clause.agent = agent
    return clause


def _object_as_subject(clause: Clause, toks: list[str], start: int, verbs: VerbClasses) -> None:
    """"the knife goes back in the drawer", "the jug needs filling": the object is the subject; the
    verb is the first inflected verb form after it (auxiliaries skipped)."""
    for k in range(start + 1, min(start + 6, len(toks))):
        w = toks[k]
        if w in (",",) or w in DETERMINERS:
            continue
        base = lemma(w)
        if base == w or not verbs.is_verb(base):
            continue
        if base in AUX or base in ("be", "have", "need", "want", "do", "get"):
            if k + 1 < len(toks) and _is_verb(toks[k + 1], verbs) and lemma(toks[k + 1]) != toks[k + 1]:
                clause.verb_index, clause.verb = k + 1, _phrasal(toks, k + 1, verbs)
            return
        clause.verb_index, clause.verb = k, _phrasal(toks, k, verbs)
        clause.subject_is_object = True
        return


def _is_verb(word: str, verbs: VerbClasses) -> bool:
    if word in DETERMINERS or not word.replace("'", "").isalpha():
        return False
    return verbs.is_verb(lemma(word))


def _phrasal(toks: list[str], i: int, verbs: VerbClasses) -> str:
    """The verb at ``i``, joined to a particle within the next three words when the pair is a
    seed verb, or when WordNet knows the pair and the verb alone is no seed ("pass it over"
    stays "pass"). A particle after the verb's object and before a noun phrase is a
    preposition ("hang the coat on the hook" stays "hang"; "pick up the cup" joins)."""
    base = lemma(toks[i])
    for j in range(i + 1, min(i + 4, len(toks))):
        if toks[j] in PARTICLES and j > i + 1 and j + 1 < len(toks) and toks[j + 1] in DETERMINERS - {"it", "them"}:
            break  # "hang the hanger on the rail": a preposition before its noun, not a particle
        if toks[j] in PARTICLES:
            pair = f"{base} {toks[j]}"
            if pair in verbs.seeds or (base not in verbs.seeds and verbs.is_verb(pair.replace(" ", "_"))):
                return pair
            break
    return base
