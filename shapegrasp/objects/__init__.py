"""The benchmark's object set: labelled primitive-part objects and their tasks."""
from .catalog import categories, load_tasks, make_object, object_ids, object_name, task_id

__all__ = ["categories", "load_tasks", "make_object", "object_ids", "object_name", "task_id"]
