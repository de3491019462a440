"""The paper's reasoner: four prompts in one conversation with the configured ``llm``."""
from __future__ import annotations

from pydantic import Field

from shapegrasp.artifacts import Observation, PartReasoning, ShapeGraph
from shapegrasp.errors import InputError
from shapegrasp.llm import LLMBackend
from shapegrasp.llm.transcript import Transcript
from shapegrasp.reasoning.chain import ChainSettings, ReasoningChain
from shapegrasp.reasoning.prompts import PromptSet
from shapegrasp.registry import register
from shapegrasp.reasoning.graph_text import render_graph_text
from shapegrasp.stage_kinds import Reasoner

TRANSCRIPT_NAME = "llm_transcript.json"
NOT_PLACED = "task not placed:"  # a task-reasoning line that begins so goes into the result's notes


@register("four_stage")
class FourStageReasoner(Reasoner):
    """Part identification then task-oriented scoring, validated TypeChat-style (Sec. III-C).

    Ablations (paper Table III): ``part_identification=false`` skips stages 1-2 (labels are
    then empty), ``task_reasoning=false`` skips stage 3, ``use_object_name=false`` says "an
    object" instead of the name. It talks to the ``llm`` component (``llm=`` in the config),
    which is built, and checked, before any stage runs.
    """

    requires = {"llm": LLMBackend}

    class Params(ChainSettings):
        """The chain's settings and what this plugin decides before the chain runs."""

        tell_gripper_width: bool | None = Field(None, description="put the gripper's max width in the "
                                                "task prompt; null: follow robot.tell_llm_gripper_width")
        include_width: bool | None = Field(None, description="per-node width in the graph text; "
                                           "null: only when the gripper width is told")
        prompts_dir: str | None = Field(None, description="folder of prompt templates replacing "
                                        "the built-in ones (shapegrasp/prompts)")

    params: Params

    def run(self, observation: Observation, graph: ShapeGraph) -> PartReasoning:
        p = self.params
        if not graph.nodes:
            raise InputError("the shape graph has no nodes: the decomposition found no parts to reason about")
        robot = self.context.robot
        tell = robot.tell_llm_gripper_width if p.tell_gripper_width is None else p.tell_gripper_width
        width = robot.gripper_max_width_cm if tell else None
        include_width = tell if p.include_width is None else p.include_width
        attributes = _unique([*observation.object_attributes, *graph.object_attributes])
        prompts = PromptSet(p.prompts_dir)
        backend: LLMBackend = self.components["llm"]
        ablations = {"part_identification": p.part_identification, "task_reasoning": p.task_reasoning,
                     "use_object_name": p.use_object_name, "gripper_width_in_prompt": width is not None}
        transcript = Transcript(
            self.context.run_dir / TRANSCRIPT_NAME, secrets=backend.secret_values(),
            meta={"backend": backend.describe(), "reasoner": p.model_dump(), "ablations": ablations,
                  "object": observation.object_name, "task": observation.task,
                  "prompt_templates": {k: str(v) for k, v in prompts.sources.items()}})
        chain = ReasoningChain(backend, prompts, transcript, p, gripper_width_cm=width, attributes=attributes)
        result = transcript.run(
            lambda: chain.run(observation.object_name, observation.task,
                              render_graph_text(graph, include_width=include_width), graph.node_ids),
            lambda r: {"labels": r.labels, "scores": r.scores})

        ids = graph.node_ids
        notes: list[str] = []
        if result.labels is None:
            labels = {nid: "" for nid in ids}
            notes.append("part identification skipped (ablation): labels are empty")
        else:
            labels = dict(result.labels)
        if not p.task_reasoning:
            notes.append("task reasoning skipped (ablation): scores asked directly")
        if not p.use_object_name:
            notes.append("object name withheld from the LLM (ablation)")
        if width is not None:
            notes.append(f"gripper max width {width:g} cm given to the LLM")
        if attributes:
            notes.append(f"object attributes in the prompt: {', '.join(attributes)}")
        # a reasoner that could not tell what the task asks says so in its task reasoning
        notes += [line.strip() for line in (result.task_reasoning or "").splitlines()
                  if line.strip().lower().startswith(NOT_PLACED)]
        if result.repairs:
            notes.append(f"{result.repairs} structured repl{'y' if result.repairs == 1 else 'ies'} "
                         f"repaired by re-asking with the validation error")
        order = {nid: i for i, nid in enumerate(ids)}
        ranking = sorted(ids, key=lambda nid: (-result.scores[nid], order[nid]))
        return PartReasoning(labels=labels, scores=dict(result.scores), ranking=ranking,
                             backend=backend.model_name, ablations=ablations, notes=notes,
                             llm_stats=transcript.stats())


def _unique(items: list[str]) -> list[str]:
    out: list[str] = []
    for it in items:
        it = str(it).strip()
        if it and it.lower() not in (o.lower() for o in out):
            out.append(it)
    return out
