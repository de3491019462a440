# Any model litellm supports, by model string (https://docs.litellm.ai/docs/providers).
# Example: llm=litellm llm.model=anthropic/claude-3-5-sonnet-20240620 llm.api_key_env=ANTHROPIC_API_KEY
plugin: litellm
model: ???              # required: a litellm model string, e.g. llm.model=openai/<name>
api_base: null          # server URL for self-hosted / OpenAI-compatible models; null: provider default
api_key_env: null       # NAME of the environment variable holding the key (never the key itself)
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
