"""Settings of the web app; the assistant's own settings ride along unchanged."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from alignbot.inputs import IMAGE_FORMATS, LIMITS

if TYPE_CHECKING:
    from alignbot.dialogue.session import AssistantConfig

MIB = 1024 * 1024


@dataclass
class WebConfig:
    # None: the CLI's defaults (memory cues, symbolic planner, offline interpreter)
    assistant: AssistantConfig | None = None
    max_upload_bytes: int = 5 * MIB
    image_formats: tuple[str, ...] = IMAGE_FORMATS  # the CLI's (alignbot.inputs)
    max_image_pixels: int = LIMITS.max_image_pixels  # the CLI's: refuse bombs before decoding
    max_scene_bytes: int = LIMITS.max_json_bytes  # a scene file's limit
    workers: int = 3  # threads doing light store work (pages, history), each with a connection
    plan_workers: int = 3  # threads planning (plan, feedback, approve), apart from the light ones
    plans_per_member: int = 1  # planning requests in flight per member; more: 429 Retry-After
    session_max_age_s: int = 14 * 24 * 3600
    # None: Secure exactly when the request came over https (behind a proxy: X-Forwarded-Proto)
    secure_cookies: bool | None = None
    login_attempts: int = 5  # failures per member name within the window, then a pause
    login_window_s: float = 300.0
    history_limit: int = 50
    # load the models at start-up, before taking requests (``alignbot serve`` does)
    warm_up: bool = False
    extra: dict[str, object] = field(default_factory=dict)

    @property
    def max_body_bytes(self) -> int:
        """Largest request body: an upload in base64 (API) or multipart, plus form fields."""
        return self.max_upload_bytes * 4 // 3 + self.max_scene_bytes + 64 * 1024
