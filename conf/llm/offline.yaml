# Deterministic commonsense reasoner: no network, no key. Speaks the same four-stage
# protocol as a real model, from the knowledge file of categories, parts and tasks.
plugin: offline
knowledge_file: null    # YAML of categories/parts/tasks; null: shapegrasp/reasoning/knowledge.yaml
cache: false            # unused: offline replies are instant
