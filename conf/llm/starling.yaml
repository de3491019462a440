# Starling-LM-7B-alpha (paper Table II) behind an OpenAI-compatible server.
# vLLM:   vllm serve berkeley-nest/Starling-LM-7B-alpha --port 8000
# Ollama: ollama pull starling-lm && ollama serve, then run with
#         llm=starling llm.api_base=http://localhost:11434/v1 llm.model=openai/starling-lm
plugin: litellm
model: openai/berkeley-nest/Starling-LM-7B-alpha  # "openai/<served name>": OpenAI-compatible server
api_base: http://localhost:8000/v1   # vLLM default; Ollama: http://localhost:11434/v1
api_key_env: null       # local servers need no key; set a variable NAME if yours does
temperature: 0.0        # 0: as deterministic as the provider allows
max_tokens: null        # reply length limit; null: provider default
timeout_s: 300.0        # a 7B model on a small GPU can be slow
max_retries: 4          # retries on rate limits (429), server errors (5xx), timeouts, connection errors
backoff_initial_s: 1.0  # first wait before a retry, s
backoff_factor: 2.0     # each further wait is this many times longer
backoff_max_s: 30.0     # cap on one wait (also caps a server's Retry-After), s
json_mode: auto         # auto | schema | json_object | off: response_format for structured replies
cache: true             # reuse replies from <cache_dir>/llm for identical requests
extra_params: {}        # more litellm.completion arguments (e.g. {top_p: 1.0}); no secrets
