"""LLM backends: a component kind (``llm``) the reasoner builds through the context."""
from .backend import LLMBackend, LLMReply, redact

__all__ = ["LLMBackend", "LLMReply", "redact"]
