"""Part words: the phrases that name an object's parts, found longest first in a task's text."""
from __future__ import annotations

import re


def normalise(text: str) -> str:
    """Lower case, words and apostrophes; a clause break (, ; : . ? !) becomes " , "."""
    text = text.lower().replace("’", "'").replace("-", " ")
    text = re.sub(r"[,;:.?!]+", " , ", text)
    text = re.sub(r"[^a-z0-9', ]+", " ", text)
    return " ".join(text.split()).strip(" ,")


class PartVocabulary:
    """Phrases that name parts: canonical part name -> the phrases that mean it."""

    def __init__(self, terms: dict[str, list[str]]) -> None:
        self.terms = {name: sorted({normalise(p) for p in [name, *phrases]}, key=len, reverse=True)
                      for name, phrases in terms.items()}
        self._phrases = sorted(((p, name) for name, ps in self.terms.items() for p in ps),
                               key=lambda x: -len(x[0]))

    def find(self, text: str) -> list[tuple[int, str, str]]:
        """(position, phrase, part) of every part phrase in ``text``, longest phrases first, no overlaps."""
        taken: list[tuple[int, int]] = []
        out: list[tuple[int, str, str]] = []
        for phrase, name in self._phrases:
            for m in re.finditer(rf"\b{re.escape(phrase)}\b", text):
                s, e = m.span()
                if any(s < te and ts < e for ts, te in taken):
                    continue
                taken.append((s, e))
                out.append((s, phrase, name))
        return sorted(out)

    def parts_in(self, text: str) -> list[str]:
        return list(dict.fromkeys(name for _, _, name in self.find(text)))
