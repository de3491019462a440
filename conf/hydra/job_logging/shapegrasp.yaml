# Plain messages on the console, everything in the run dir's shapegrasp.log.
version: 1
formatters:
  simple:
    format: "%(message)s"
  detailed:
    format: "[%(asctime)s][%(name)s][%(levelname)s] %(message)s"
handlers:
  console:
    class: logging.StreamHandler
    formatter: simple
    stream: ext://sys.stdout
  file:
    class: logging.FileHandler
    formatter: detailed
    filename: ${hydra.runtime.output_dir}/shapegrasp.log
root:
  level: INFO
  handlers: [console, file]
loggers:
  httpx: {level: WARNING}
  LiteLLM: {level: WARNING}
disable_existing_loggers: false
