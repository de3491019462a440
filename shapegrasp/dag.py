"""The pipeline DAG: the run order comes from what each stage reads and writes (a la Kedro).

Wiring problems (an input no selected stage produces, two producers of one artifact, a
cycle) fail when the :class:`Pipeline` is constructed, before any stage runs.
"""
from __future__ import annotations

import graphlib
import time
from dataclasses import dataclass, field
from typing import Any

from pydantic import ValidationError

from .errors import InputError, PipelineError
from .stage_kinds import Stage


def _tag(exc: BaseException, slot: str) -> BaseException:
    """Remember which stage slot an exception came from (read by the CLI)."""
    if not hasattr(exc, "stage_slot"):
        try:
            exc.stage_slot = slot  # type: ignore[attr-defined]
        except AttributeError:  # pragma: no cover - exotic exception types
            pass
    return exc


@dataclass
class PipelineRun:
    """Everything a run produced: artifacts by name and wall time per stage slot."""

    artifacts: dict[str, Any] = field(default_factory=dict)
    timings_s: dict[str, float] = field(default_factory=dict)


class Pipeline:
    """Stages wired by artifact names. Wiring errors fail here, before any stage runs."""

    def __init__(self, stages: dict[str, Stage]) -> None:
        self.stages = dict(stages)
        self.producer: dict[str, str] = {}
        for slot, stage in self.stages.items():
            for out in stage.outputs:
                if out in self.producer:
                    raise PipelineError(f"artifact '{out}' is produced by two stages: "
                                        f"'{self.producer[out]}' and '{slot}'")
                self.producer[out] = slot
        self.depends: dict[str, set[str]] = {}
        for slot, stage in self.stages.items():
            deps = set()
            for inp in stage.inputs:
                if inp in self.producer:
                    deps.add(self.producer[inp])
                elif inp not in stage.optional_inputs:
                    hint = stage.input_hints.get(inp)
                    raise PipelineError(f"stage '{slot}' ({type(stage).__name__}) needs artifact "
                                        f"'{inp}', which no selected stage produces"
                                        + (f": {hint}" if hint else ""))
            self.depends[slot] = deps
        sorter = graphlib.TopologicalSorter(self.depends)
        try:
            self.order = list(sorter.static_order())
        except graphlib.CycleError as exc:
            cycle = " -> ".join(exc.args[1])
            raise PipelineError(f"the stages form a cycle: {cycle}") from None

    def describe(self) -> str:
        """The DAG as text: one line per stage, in run order, with what it reads and writes."""
        lines = []
        for slot in self.order:
            st = self.stages[slot]
            ins = [f"{i}{'?' if i in st.optional_inputs and i not in self.producer else ''}"
                   for i in st.inputs]
            plugin = f"{type(st).kind}/{st.plugin_name}"
            lines.append(f"{slot:<14} {plugin:<26} [{', '.join(ins) or '-'}] -> [{', '.join(st.outputs)}]")
        return "\n".join(lines)

    def run(self) -> PipelineRun:
        result = PipelineRun()
        for slot in self.order:
            stage = self.stages[slot]
            kwargs = {name: result.artifacts.get(name) for name in stage.inputs}
            t0 = time.perf_counter()
            try:
                returned = stage.run(**kwargs)
                outputs = stage.collect_outputs(returned, slot)
                result.artifacts.update(outputs)
                result.artifacts.update({k: v for k, v in stage.amend(kwargs, outputs).items() if k in kwargs})
            except ValidationError as exc:
                # An artifact's validator rejected what the stage built from its input.
                err = exc.errors()[0]
                msg = str(err.get("ctx", {}).get("error") or err.get("msg"))
                raise _tag(InputError(msg.removeprefix("Value error, ")), slot) from None
            except Exception as exc:
                raise _tag(exc, slot)
            finally:
                result.timings_s[slot] = round(time.perf_counter() - t0, 4)
        return result
