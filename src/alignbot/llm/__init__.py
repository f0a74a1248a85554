"""Shared plumbing for the OpenAI-compatible backends: client config, retries, prompts.

Nothing here imports ``openai`` at module import; the client does it on first use.
"""

from alignbot.llm.client import (
    ChatClient,
    ChatError,
    ClientConfig,
    client_config,
    image_data_url,
    user_message,
)

__all__ = [
    "ChatClient",
    "ChatError",
    "ClientConfig",
    "client_config",
    "image_data_url",
    "user_message",
]
