"""Errors a user can act on. The CLI prints their message on one line and exits non-zero."""


class ShapeGraspError(Exception):
    """Base class: a problem with the user's input, configuration or environment."""


class ConfigError(ShapeGraspError):
    """A configuration value or plugin selection is invalid."""


class PluginError(ConfigError):
    """A plugin could not be found, loaded or registered."""


class PipelineError(ConfigError):
    """The stages selected cannot be wired into a valid DAG."""


class InputError(ShapeGraspError):
    """The observation (images, depth, camera, in-points, mask) is unusable."""


class StageError(ShapeGraspError):
    """A stage failed on valid input (e.g. CoACD raised, the LLM never gave a valid reply)."""


class MissingDependencyError(ShapeGraspError):
    """An optional package, checkpoint file or API key the selected plugin needs is missing."""
