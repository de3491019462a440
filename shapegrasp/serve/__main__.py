"""``python -m shapegrasp.serve``: start the grasp service (uvicorn on 127.0.0.1:8080 by default).

    python -m shapegrasp.serve --workers 2 --port 8080
    python -m shapegrasp.serve --override llm=gpt4      # OPENAI_API_KEY from this environment

Every flag can also come from ``SHAPEGRASP_SERVE_<FLAG>`` (``SHAPEGRASP_SERVE_WORKERS=4``;
overrides separated by ``;``). Stop with Ctrl-C or SIGTERM: in-flight requests finish, then
the workers exit.
"""
from __future__ import annotations

import argparse
import logging
import sys

from .request_options import DEFAULT_OPTIONS
from .settings import ServiceSettings


def parse_args(argv: list[str] | None = None) -> dict:
    fields = ServiceSettings.model_fields
    p = argparse.ArgumentParser(prog="python -m shapegrasp.serve", description=(
        "ShapeGrasp grasp service: POST /grasp, GET /health, docs at /docs."))
    for name in ("host", "port", "workers", "output_root", "max_request_mb", "max_pixels", "request_timeout_s",
                 "max_queue", "recycle_after", "warmup", "keep_runs", "keep_days", "keep_mb", "min_free_mb",
                 "header_timeout_s", "body_timeout_s", "log_level"):
        info = fields[name]
        p.add_argument(f"--{name.replace('_', '-')}", dest=name, default=None,
                       help=f"{info.description} (default: {info.default})")
    p.add_argument("--override", dest="overrides", action="append", default=None, metavar="KEY=VALUE",
                   help=fields["overrides"].description + "; repeat the flag for several")
    p.add_argument("--allow-option", dest="allow_options", action="append", default=None, metavar="KEY",
                   help=fields["allow_options"].description + f"; default list: {', '.join(DEFAULT_OPTIONS)}")
    p.add_argument("--no-keep-inputs", dest="keep_inputs", action="store_false", default=None,
                   help="do not keep the uploaded files in the run dirs")
    return vars(p.parse_args(argv))


def check_operator_overrides(overrides: list[str]) -> str | None:
    """The CLI's one-line message for overrides that do not compose (``llm=gtp4``) or that name
    an experiment by path, or None: checked here so that a typo fails at once, not in every
    worker's warm-up."""
    from ..api import Session
    from ..cli import unknown_group_option
    from ..conf_dir import CONF_DIR
    from ..errors import ConfigError
    from ..input_checks import experiment_problem
    from .worker import SCENE

    if (problem := experiment_problem(list(overrides), CONF_DIR)) is not None:
        return problem
    if (problem := unknown_group_option(list(overrides), [CONF_DIR])) is not None:
        return problem
    try:
        Session([SCENE, *overrides]).config
    except ConfigError as exc:
        return str(exc)
    return None


def main(argv: list[str] | None = None) -> None:
    from pydantic import ValidationError

    from ..errors import ConfigError

    try:
        settings = ServiceSettings.from_env(**parse_args(argv))
    except ValidationError as exc:
        err = exc.errors()[0]
        print(f"error: --{'-'.join(map(str, err['loc']))}: {err['msg']}", file=sys.stderr)
        sys.exit(2)
    if (problem := check_operator_overrides(settings.overrides)) is not None:
        print(f"error: --override: {problem}", file=sys.stderr)
        sys.exit(2)
    import uvicorn

    from .app import create_app
    from .http_timeouts import header_timeout_protocol

    logging.basicConfig(level=settings.log_level.upper(), format="%(asctime)s %(name)s %(levelname)s %(message)s")
    try:
        app = create_app(settings)
    except (ConfigError, OSError) as exc:  # a bad --allow-option, an output root in use or unwritable
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
    config = uvicorn.Config(app, host=settings.host, port=settings.port, log_level=settings.log_level,
                            timeout_graceful_shutdown=30, http=header_timeout_protocol(settings.header_timeout_s))
    server = uvicorn.Server(config)
    server.run()
    if not server.started:  # the workers did not warm up (a bad --override): the log said why
        sys.exit(3)


if __name__ == "__main__":
    main()
