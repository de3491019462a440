"""The offline reasoner's commonsense knowledge (``knowledge.yaml``): categories, parts, tasks."""
from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from ...errors import ConfigError

KNOWLEDGE_FILE = Path(__file__).resolve().parent / "knowledge.yaml"
TASK_TYPES = ("use", "handover", "pickup", "clean")


@dataclass
class PartKnowledge:
    """What one part of a category looks like from above and why it matters."""

    name: str
    role: str = "other"
    area: tuple[float, float] | None = None
    elongation: tuple[float, float] | None = None
    position: str | None = None
    width: str | None = None
    across: bool | None = None
    shapes: list[str] = field(default_factory=list)
    colors: list[str] = field(default_factory=list)
    largest: bool = False
    required: bool = True
    hazards: list[str] = field(default_factory=list)
    heats: bool = False
    why: str = ""
    several: bool = False  # the object has more than one, apart from each other
    attached_to: str | None = None  # the part it is fixed to (it should touch it)
    when_task: list[str] = field(default_factory=list)  # only expected when the task says one of these
    replaces: str | None = None  # the part it takes the place of when expected (a lid over a pot)
    part_of: str | None = None  # the part it belongs to when it is not a node of its own (a rim: the body)


@dataclass
class Category:
    """An object category: its parts, task preferences and extra task phrases."""

    name: str
    aliases: list[str]
    parts: list[PartKnowledge]
    tasks: dict[str, dict[str, float]]
    task_phrases: dict[str, list[str]]
    drink: bool = False  # a vessel one drinks from (a hot one is handed over by its body)

    def parts_for(self, task: str) -> list[PartKnowledge]:
        """The parts to expect for this task: a ``when_task`` part only when the task mentions
        it, and then instead of the part it ``replaces``."""
        text = " " + _norm(task) + " "
        active = {p.name for p in self.parts if p.when_task and any(
            re.search(rf"\b{re.escape(_norm(w))}\b", text) for w in p.when_task)}
        replaced = {p.replaces for p in self.parts if p.name in active and p.replaces}
        return [p for p in self.parts if (not p.when_task or p.name in active) and p.name not in replaced]

    def part(self, label: str) -> PartKnowledge | None:
        """The part a label names (exact, then ignoring case/plurals, then word overlap)."""
        key = _norm(label)
        for p in self.parts:
            if _norm(p.name) == key:
                return p
        words = set(key.split())
        for p in self.parts:
            if set(_norm(p.name).split()) <= words:
                return p
        return None


@dataclass
class Knowledge:
    categories: list[Category]
    task_types: dict[str, list[str]]
    role_defaults: dict[str, dict[str, float]]
    hazard_caps: dict[str, dict[str, float]]
    part_terms: dict[str, list[str]] = field(default_factory=dict)  # part -> phrases naming it
    language: dict[str, Any] = field(default_factory=dict)  # word lists of the task reader
    generic_parts: list[PartKnowledge] = field(default_factory=list)  # parts any object may have
    generic_default: list[str] = field(default_factory=list)  # those expected of an unknown object

    def generic_part(self, label: str | None) -> PartKnowledge | None:
        """The generic part a label names (exact name, then ignoring case / plurals)."""
        if not label:
            return None
        key = _norm(label)
        return next((p for p in self.generic_parts if _norm(p.name) == key), None)

    def generic_parts_for(self, named: list[str]) -> list[PartKnowledge]:
        """The parts to expect of an object the knowledge does not know: the default set, plus
        the generic parts the task names, which are then expected to be there (a part that is
        part of another stands for its owner)."""
        from dataclasses import replace

        owners = [self.part_of(n) for n in named]
        names = list(dict.fromkeys([*self.generic_default, *owners]))
        return [replace(p, required=True) if n in owners else p
                for n in names if (p := self.generic_part(n)) is not None]

    def part_of(self, name: str) -> str:
        """The part ``name`` is a node of: itself, or its owner (rim -> body)."""
        part = self.generic_part(name)
        return part.part_of if part is not None and part.part_of else name

    def category(self, object_name: str | None) -> Category | None:
        """The category an object name refers to: exact name/alias, else the longest
        name/alias contained in it as whole words (``claw hammer`` -> hammer)."""
        if not object_name:
            return None
        name = _norm(object_name)
        best: tuple[int, Category] | None = None
        for cat in self.categories:
            for alias in [cat.name, *cat.aliases]:
                a = _norm(alias)
                if a == name:
                    return cat
                if re.search(rf"\b{re.escape(a)}\b", name) and (best is None or len(a) > best[0]):
                    best = (len(a), cat)
        return best[1] if best else None

    def task_type(self, task: str, category: Category | None) -> tuple[str | None, str | None]:
        """(task type, the phrase that decided it); the longest matching phrase wins."""
        text = " " + _norm(task) + " "
        best: tuple[int, str, str] | None = None
        sources = list(self.task_types.items())
        if category is not None:
            sources = list(category.task_phrases.items()) + sources
        for ttype, phrases in sources:
            for ph in phrases:
                p = _norm(ph)
                if p and re.search(rf"\b{re.escape(p)}\b", text) and (best is None or len(p) > best[0]):
                    best = (len(p), ttype, ph)
        return (best[1], best[2]) if best else (None, None)


def _norm(text: str) -> str:
    text = re.sub(r"[^a-z0-9 ]+", " ", text.lower().replace("'s", "s"))
    words = [w for w in text.split() if w not in ("a", "an", "the")]
    words = [w[:-1] if len(w) > 3 and w.endswith("s") and not w.endswith("ss") else w for w in words]
    return " ".join(words)


def _range(v: Any) -> tuple[float, float] | None:
    if v is None:
        return None
    lo, hi = v
    return float(lo), float(hi)


@functools.lru_cache(maxsize=4)
def load_knowledge(path: str | None = None) -> Knowledge:
    """Parse the knowledge file (the built-in one unless ``path`` is given)."""
    file = Path(path) if path else KNOWLEDGE_FILE
    try:
        raw = yaml.safe_load(file.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f"cannot read the offline reasoner's knowledge file {file}: {exc}") from None
    cats = []
    for cname, c in (raw.get("categories") or {}).items():
        parts = _parse_parts(c.get("parts") or {})
        tasks = {k: {pk: float(pv) for pk, pv in v.items()} for k, v in (c.get("tasks") or {}).items()}
        for k, table in tasks.items():
            unknown = set(table) - {p.name for p in parts}
            if unknown:
                raise ConfigError(f"{file}: category {cname!r} task {k!r} scores unknown part(s) "
                                  f"{sorted(unknown)}")
        cats.append(Category(name=cname, aliases=list(c.get("aliases", [])), parts=parts, tasks=tasks,
                             task_phrases={k: list(v) for k, v in (c.get("task_phrases") or {}).items()},
                             drink=bool(c.get("drink", False))))
    generic = raw.get("generic_parts") or {}
    language = {k: (dict(v) if isinstance(v, dict) else list(v or []))
                for k, v in (raw.get("language") or {}).items()}
    # a receiver who will do any of the uses the task types name uses the object at once
    language["receiver_uses"] = list(dict.fromkeys(language.get("receiver_uses", [])
                                                   + list(raw["task_types"].get("use", []))))
    return Knowledge(categories=cats, task_types={k: list(v) for k, v in raw["task_types"].items()},
                     role_defaults={k: dict(v) for k, v in raw["role_defaults"].items()},
                     hazard_caps={k: dict(v) for k, v in raw["hazard_caps"].items()},
                     part_terms={k: list(v or []) for k, v in (raw.get("part_terms") or {}).items()},
                     language=language,
                     generic_parts=_parse_parts(generic.get("parts") or {}),
                     generic_default=list(generic.get("default") or []))


def _parse_parts(raw: dict[str, Any]) -> list[PartKnowledge]:
    parts = []
    for pname, pd in raw.items():
        pd = dict(pd or {})
        parts.append(PartKnowledge(
            name=pname, role=pd.get("role", "other"), area=_range(pd.get("area")),
            elongation=_range(pd.get("elongation")), position=pd.get("position"),
            width=pd.get("width"), across=pd.get("across"), shapes=list(pd.get("shapes", [])),
            colors=list(pd.get("colors", [])), largest=bool(pd.get("largest", False)),
            required=bool(pd.get("required", True)), hazards=list(pd.get("hazards", [])),
            heats=bool(pd.get("heats", False)), why=str(pd.get("why", "")),
            several=bool(pd.get("several", False)), attached_to=pd.get("attached_to"),
            when_task=list(pd.get("when_task", [])), replaces=pd.get("replaces"), part_of=pd.get("part_of")))
    return parts
