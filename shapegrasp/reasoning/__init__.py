"""The reasoner's chain, its structured-reply schemas, prompt templates and the offline knowledge."""
