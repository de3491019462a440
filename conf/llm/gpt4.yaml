# OpenAI GPT-4 (paper Table II, "ShapeGrasp (GPT-4)"). Needs OPENAI_API_KEY in the environment.
# gpt-4o supports JSON-schema replies, so json_mode=auto sends the schema as response_format.
plugin: litellm
model: gpt-4o              # GPT-4 family; the paper used GPT-4 (set gpt-4-turbo or gpt-4-0613 to match it)
api_base: null          # server URL for self-hosted / OpenAI-compatible models; null: provider default
api_key_env: OPENAI_API_KEY  # export OPENAI_API_KEY=sk-... before running
temperature: 0.0        # 0: as deterministic as the provider allows
max_tokens: null        # reply length limit; null: provider default
timeout_s: 120.0        # seconds to wait for one reply
max_retries: 4          # retries on rate limits (429), server errors (5xx), timeouts, connection errors
backoff_initial_s: 1.0  # first wait before a retry, s
backoff_factor: 2.0     # each further wait is this many times longer
backoff_max_s: 30.0     # cap on one wait (also caps a server's Retry-After), s
json_mode: auto         # auto | schema | json_object | off: response_format for structured replies
cache: true             # reuse replies from <cache_dir>/llm for identical requests
extra_params: {}        # more litellm.completion arguments (e.g. {top_p: 1.0}); no secrets
