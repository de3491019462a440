"""reasoner=vlm_marks: the paper's GPT-4V baseline (Table II), through a vision model.

The image with the graph's parts outlined and numbered (also written as ``marks.png``) goes
to the ``llm`` backend in one message with the question which part to grasp for the task;
the chosen part ranks first (score ``score_max``), the others follow in graph order (score
``score_min``), and no part labels are produced. The backend must take images
(``llm=gpt4``'s gpt-4o does; ``llm.vision=true`` for a model litellm does not know).
"""
from __future__ import annotations

from typing import Any

from pydantic import Field

from shapegrasp.artifacts import Observation, PartReasoning, ShapeGraph
from shapegrasp.errors import InputError, MissingDependencyError
from shapegrasp.llm import LLMBackend
from shapegrasp.llm.transcript import Transcript
from shapegrasp.reasoning.marks import ask_for_part, marks_image
from shapegrasp.reasoning.prompts import PromptSet
from shapegrasp.registry import register
from shapegrasp.stage_kinds import Reasoner

TRANSCRIPT_NAME = "llm_transcript.json"
PICTURE_NAME = "marks.png"


@register("vlm_marks")
class VLMMarksReasoner(Reasoner):
    """One image with numbered parts, one question: which part to grasp (GPT-4V baseline)."""

    requires = {"llm": LLMBackend}

    class Params(Reasoner.Params):
        use_object_name: bool = Field(True, description="give the object's name (false: 'an object')")
        max_repairs: int = Field(2, ge=0, description="re-asks after an invalid reply")
        max_tokens: int = Field(64, ge=1, description="token budget of the reply")
        score_min: float = Field(0.0, description="score of the parts not chosen")
        score_max: float = Field(10.0, description="score of the chosen part")
        prompts_dir: str | None = Field(None, description="folder of prompt templates replacing the "
                                        "built-in ones (marks.txt, marks_repair.txt)")

    def __init__(self, params: Any, context: Any, components: Any = None) -> None:
        super().__init__(params, context, components)
        backend: LLMBackend = self.components["llm"]
        if not backend.supports_vision:
            raise MissingDependencyError(
                f"reasoner=vlm_marks sends an image of the numbered parts to a vision model, but the llm "
                f"backend ({backend.title}) takes no images: use llm=gpt4 (gpt-4o; needs OPENAI_API_KEY), or "
                f"llm=litellm llm.model=<a vision model> (llm.vision=true where litellm does not know the model)")

    def run(self, observation: Observation, graph: ShapeGraph) -> PartReasoning:
        p = self.params
        if not graph.nodes:
            raise InputError("the shape graph has no nodes: the decomposition found no parts to choose from")
        backend: LLMBackend = self.components["llm"]
        image = marks_image(observation.rgb, graph)
        picture = self.picture_path(PICTURE_NAME)
        if picture is not None:
            from shapegrasp.drawing import save_png

            save_png(picture, image)
        prompts = PromptSet(p.prompts_dir)
        ablations = {"part_identification": False, "task_reasoning": False, "use_object_name": p.use_object_name,
                     "gripper_width_in_prompt": False}
        numbering = {str(i + 1): n.id for i, n in enumerate(graph.nodes)}
        transcript = Transcript(
            self.context.run_dir / TRANSCRIPT_NAME, secrets=backend.secret_values(),
            meta={"backend": backend.describe(), "reasoner": {"plugin": self.plugin_name, **p.model_dump()},
                  "ablations": ablations, "object": observation.object_name, "task": observation.task,
                  "numbering": numbering, "prompt_templates": {k: str(prompts.sources[k])
                                                               for k in ("marks", "marks_repair")}})
        choice = transcript.run(
            lambda: ask_for_part(backend, prompts, transcript, rgb_marked=image, node_ids=graph.node_ids,
                                 object_name=observation.object_name, task=observation.task,
                                 use_object_name=p.use_object_name, max_repairs=p.max_repairs,
                                 max_tokens=p.max_tokens, image_note=PICTURE_NAME),
            lambda c: {"part": c.number, "node": c.node_id})
        ids = graph.node_ids
        ranking = [choice.node_id] + [n for n in ids if n != choice.node_id]
        scores = {n: float(p.score_max if n == choice.node_id else p.score_min) for n in ids}
        notes = [f"vision-model baseline: part {choice.number} of {len(ids)} chosen on the numbered image "
                 f"({PICTURE_NAME}); no part labels, the other parts rank in graph order"]
        if choice.repairs:
            notes.append(f"{choice.repairs} repl{'y' if choice.repairs == 1 else 'ies'} repaired by re-asking")
        if not p.use_object_name:
            notes.append("object name withheld from the model (ablation)")
        return PartReasoning(labels={n: "" for n in ids}, scores=scores, ranking=ranking,
                             backend=backend.model_name, ablations=ablations, notes=notes,
                             llm_stats=transcript.stats())
