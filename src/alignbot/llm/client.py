"""One chat-completions client for every OpenAI-compatible backend (OpenAI, vLLM, LLaMA-Factory).

Retries are ours, not the ``openai`` package's (it is built with ``max_retries=0``), so that the
policy is the same for every server and the tests can prove it: timeouts, 429 and 5xx are
retried with bounded exponential backoff (a 429's ``Retry-After`` is honoured up to the cap);
everything else is a :class:`ChatError` at once, with one line that says what to check. The API
key never appears in a message or a log line.
"""

from __future__ import annotations

import base64
import logging
import os
import re
import time
from collections.abc import Callable, Mapping, Sequence
from email.utils import parsedate_to_datetime
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

from pydantic import BaseModel, ConfigDict, Field, SecretStr, ValidationError

from alignbot.errors import BackendError, InputError

log = logging.getLogger(__name__)

BASE_URL_ENV = ("ALIGNBOT_OPENAI_BASE_URL", "OPENAI_BASE_URL")
API_KEY_ENV = "OPENAI_API_KEY"
TIMEOUT_ENV = "ALIGNBOT_LLM_TIMEOUT_S"
REMOTE_TIMEOUT_S, LOCAL_TIMEOUT_S = 60.0, 600.0
_LOOPBACK = {"localhost", "127.0.0.1", "::1", "0.0.0.0"}
LOCAL_API_KEY = "not-needed"  # local servers (vLLM, LLaMA-Factory) accept any key
_KEY_PATTERN = re.compile(r"\b(sk-[A-Za-z0-9_*\-]{3,}|Bearer\s+\S+)")
_IMAGE_TYPES = {
    b"\x89PNG": "image/png",
    b"\xff\xd8\xff": "image/jpeg",
    b"GIF8": "image/gif",
    b"RIFF": "image/webp",
    b"BM": "image/bmp",
}

Message = dict[str, Any]


class ClientConfig(BaseModel):
    """Where the model server is and how to call it; the env fills in what is not given."""

    model_config = ConfigDict(frozen=True)

    model: str
    base_url: str | None = None  # None: ALIGNBOT_OPENAI_BASE_URL, OPENAI_BASE_URL, then OpenAI
    api_key: SecretStr | None = None  # None: OPENAI_API_KEY, or a placeholder for a local server
    temperature: float = Field(default=0.5, ge=0.0, le=2.0)
    max_tokens: int = Field(default=1000, gt=0)
    timeout_s: float | None = Field(default=None, gt=0)  # None: see resolved_timeout_s
    max_retries: int = Field(default=3, ge=0, le=20)
    backoff_s: float = Field(default=1.0, ge=0)  # first wait; doubles each retry
    max_backoff_s: float = Field(default=30.0, ge=0)  # cap, also for Retry-After
    base_url_env: tuple[str, ...] = BASE_URL_ENV  # env variables tried in order for base_url

    def resolved_base_url(self) -> str | None:
        if self.base_url:
            return self.base_url.rstrip("/")
        for name in self.base_url_env:
            if value := os.environ.get(name, "").strip():
                return value.rstrip("/")
        return None

    def resolved_timeout_s(self) -> float:
        """Seconds to wait for one answer: as given, else ``ALIGNBOT_LLM_TIMEOUT_S``, else 60 s
        for a remote service and 600 s for a server on this machine (a CPU llama.cpp writes a
        few tokens a second, and a request sent again only starts the work over)."""
        if self.timeout_s is not None:
            return self.timeout_s
        if value := os.environ.get(TIMEOUT_ENV, "").strip():
            try:
                seconds = float(value)
            except ValueError:
                raise InputError(f"{TIMEOUT_ENV}={value!r} is not a number of seconds") from None
            if seconds > 0:
                return seconds
            raise InputError(f"{TIMEOUT_ENV} must be more than 0 seconds")
        host = urlsplit(self.resolved_base_url() or "").hostname or ""
        return LOCAL_TIMEOUT_S if host in _LOOPBACK else REMOTE_TIMEOUT_S

    def resolved_api_key(self) -> str:
        if self.api_key is not None and self.api_key.get_secret_value():
            return self.api_key.get_secret_value()
        if value := os.environ.get(API_KEY_ENV, "").strip():
            return value
        if self.resolved_base_url() is not None:
            return LOCAL_API_KEY
        raise BackendError(
            f"no API key for OpenAI: set {API_KEY_ENV}, or point --base-url at a local server"
        )

    def where(self) -> str:
        """The server, for messages: host and path without any credentials in the URL."""
        url = self.resolved_base_url()
        if url is None:
            return "api.openai.com"
        parts = urlsplit(url)
        return f"{parts.hostname or url}{f':{parts.port}' if parts.port else ''}{parts.path}"


def client_config(**values: Any) -> ClientConfig:
    """A :class:`ClientConfig`, with a bad option reported as one line to fix."""
    try:
        return ClientConfig(**values)
    except ValidationError as exc:
        first = exc.errors()[0]
        field = ".".join(str(part) for part in first["loc"]) or "option"
        raise InputError(f"invalid model-server option {field}: {first['msg']}") from None


class ChatError(BackendError):
    """A model server failure; ``status`` is the HTTP status when the server answered."""

    def __init__(self, message: str, status: int | None = None) -> None:
        super().__init__(message)
        self.status = status


def image_data_url(path: Path | str) -> str:
    """The image file as a base64 ``data:`` URL, the form chat servers accept inline."""
    file = Path(path)
    try:
        data = file.read_bytes()
    except FileNotFoundError:
        raise InputError(f"image file not found: {file}: check --image") from None
    except OSError as exc:
        raise InputError(f"cannot read image {file}: {exc.strerror}") from None
    mime = next((kind for magic, kind in _IMAGE_TYPES.items() if data.startswith(magic)), None)
    if mime == "image/webp" and data[8:12] != b"WEBP":
        mime = None  # a RIFF file that is not WebP (WAV, AVI)
    if mime is None:
        raise InputError(f"{file} is not a PNG, JPEG, GIF, WebP or BMP image: check --image")
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def user_message(text: str, image: Path | str | None = None) -> Message:
    """A user chat message; with an image, the multi-part form (text, then the image)."""
    if image is None:
        return {"role": "user", "content": text}
    return {
        "role": "user",
        "content": [
            {"type": "text", "text": text},
            {"type": "image_url", "image_url": {"url": image_data_url(image)}},
        ],
    }


def redact(text: str, secret: str | None = None) -> str:
    """``text`` with the key (and anything shaped like one) masked, on one line."""
    if secret and secret != LOCAL_API_KEY:
        text = text.replace(secret, "***")
    text = _KEY_PATTERN.sub("***", text)
    return " ".join(text.split())[:300]


def retry_after(headers: Mapping[str, str] | None) -> float | None:
    """Seconds a 429 asks us to wait (``retry-after-ms``, ``Retry-After`` seconds or date)."""
    if not headers:
        return None
    lowered = {key.lower(): value for key, value in headers.items()}
    try:
        if "retry-after-ms" in lowered:
            return max(float(lowered["retry-after-ms"]) / 1000.0, 0.0)
        value = lowered.get("retry-after")
        if value is None:
            return None
        try:
            return max(float(value), 0.0)
        except ValueError:
            when = parsedate_to_datetime(value)
            return max(when.timestamp() - time.time(), 0.0)
    except (TypeError, ValueError, OverflowError):
        return None


class ChatClient:
    """Chat completions against one server with the retry policy above."""

    def __init__(
        self, config: ClientConfig, *, sleep: Callable[[float], None] = time.sleep
    ) -> None:
        self.config = config
        self._sleep = sleep
        self._client: Any = None
        self._key: str | None = None

    def _openai(self) -> Any:
        if self._client is None:
            openai = _openai_module()
            self._key = self.config.resolved_api_key()
            self._client = openai.OpenAI(
                api_key=self._key,
                base_url=self.config.resolved_base_url(),
                timeout=self.config.resolved_timeout_s(),
                max_retries=0,
            )
        return self._client

    def complete(
        self,
        messages: Sequence[Message],
        *,
        response_format: Mapping[str, Any] | None = None,
        temperature: float | None = None,
        max_tokens: int | None = None,
    ) -> str:
        """The assistant's text for ``messages`` ('' when the server sends no content)."""
        body: dict[str, Any] = {
            "model": self.config.model,
            "messages": list(messages),
            "temperature": self.config.temperature if temperature is None else temperature,
            "max_tokens": self.config.max_tokens if max_tokens is None else max_tokens,
        }
        if response_format is not None:
            body["response_format"] = dict(response_format)
        key = (self.config.where(), self.config.model)
        if key in _TEXT_ONLY:
            body["messages"] = without_images(body["messages"])
        try:
            response = self._with_retries(lambda: self._openai().chat.completions.create(**body))
        except ChatError as exc:
            if not (_has_images(body["messages"]) and _refuses_images(exc)):
                raise
            # a text-only model (its chat template takes no image parts): the prompt gives the
            # scene in words as well, so it is asked again without the picture
            log.info("%s takes no images (%s); asking with the scene in words", key[0], exc.status)
            _TEXT_ONLY.add(key)
            body["messages"] = without_images(body["messages"])
            response = self._with_retries(lambda: self._openai().chat.completions.create(**body))
        choices = getattr(response, "choices", None) or []
        if not choices:
            return ""
        return str(getattr(choices[0].message, "content", None) or "")

    def complete_json(
        self, messages: Sequence[Message], schema: Mapping[str, Any], *, name: str = "answer"
    ) -> str:
        """The assistant's text for ``messages``, asking for JSON of ``schema`` in the first way
        this server takes: ``json_schema`` (OpenAI, vLLM), then ``json_object`` with the schema
        (llama.cpp), then plain text (the prompt asks for JSON). A way the server refuses, with
        a 4xx or a 5xx that names the request's format, is not tried again in this process."""
        key = (self.config.where(), self.config.model)
        for mode in STRUCTURED_MODES[
            STRUCTURED_MODES.index(_SERVER_MODES.get(key, "json_schema")) :
        ]:
            try:
                answer = self.complete(
                    messages, response_format=_response_format(mode, schema, name)
                )
            except ChatError as exc:
                if mode == "plain" or not _refuses_format(exc):
                    raise
                log.info("%s refused %s output (%s); trying the next way", key[0], mode, exc.status)
                _SERVER_MODES[key] = STRUCTURED_MODES[STRUCTURED_MODES.index(mode) + 1]
                continue
            _SERVER_MODES[key] = mode
            return answer
        raise AssertionError("unreachable")  # plain text either answers or raises

    def models(self) -> list[str]:
        """The model ids the server offers (one try, no retries); [] when it cannot say."""
        try:
            return sorted(str(model.id) for model in self._openai().models.list())
        except Exception as exc:  # only used to improve an error message
            log.debug("listing models at %s failed: %s", self.config.where(), type(exc).__name__)
            return []

    def _with_retries(self, call: Callable[[], Any]) -> Any:
        openai = _openai_module()
        config = self.config
        tries = config.max_retries + 1
        for attempt in range(tries):
            try:
                return call()
            except (openai.APITimeoutError, openai.APIStatusError) as exc:
                retriable, reason, wait = self._classify(exc, attempt)
                if not retriable or attempt + 1 >= tries:
                    raise self._final_error(exc, reason, attempt + 1) from None
                log.warning(
                    "%s %s; retry %d of %d in %.2fs",
                    config.where(),
                    reason,
                    attempt + 1,
                    config.max_retries,
                    wait,
                )
                self._sleep(wait)
            except openai.APIConnectionError:
                raise ChatError(
                    f"cannot reach the model server at {config.where()}: check that it is "
                    f"running and --base-url (or {config.base_url_env[0]})"
                ) from None
            except openai.OpenAIError as exc:
                raise ChatError(
                    f"model server at {config.where()} failed: {redact(str(exc), self._key)}"
                ) from None
        raise AssertionError("unreachable")  # the loop returns or raises

    def _backoff(self, attempt: int) -> float:
        return float(min(self.config.backoff_s * (2**attempt), self.config.max_backoff_s))

    def _classify(self, exc: Exception, attempt: int) -> tuple[bool, str, float]:
        """(retriable, reason for the log, seconds to wait)."""
        openai = _openai_module()
        if isinstance(exc, openai.APITimeoutError):
            seconds = self.config.resolved_timeout_s()
            if _read_timeout(exc):  # the server took it and is still writing: sent again, the
                return False, f"gave no answer within {seconds:g}s", 0.0  # work starts over
            return True, f"gave no answer within {seconds:g}s", self._backoff(attempt)
        status = int(getattr(exc, "status_code", 0) or 0)
        if status == 429:
            if _error_code(exc) == "insufficient_quota":
                return False, "quota exhausted", 0.0
            asked = retry_after(getattr(getattr(exc, "response", None), "headers", None))
            wait = self._backoff(attempt) if asked is None else asked
            return True, "rate limited (429)", min(wait, self.config.max_backoff_s)
        if status >= 500 and _names_the_request(exc):
            return False, f"cannot serve this request ({status})", 0.0  # the same every time
        if status >= 500:
            return True, f"server error ({status})", self._backoff(attempt)
        return False, f"refused the request ({status})", 0.0

    def _final_error(self, exc: Exception, reason: str, tries: int) -> ChatError:
        openai = _openai_module()
        where, model = self.config.where(), self.config.model
        status = getattr(exc, "status_code", None)
        detail = redact(_error_message(exc), self._key)
        if isinstance(exc, openai.APITimeoutError):
            text = (
                f"no answer from {where} within {self.config.resolved_timeout_s():g}s after "
                f"{tries} tries: check that the server is up, or raise {TIMEOUT_ENV}"
            )
        elif status == 429 and reason == "quota exhausted":
            text = f"quota exhausted at {where} (429): check the account's plan and billing"
        elif status == 429:
            text = (
                f"rate limited by {where} (429) after {tries} tries: wait a minute, or raise "
                "max_retries"
            )
        elif status is not None and status >= 500:
            text = f"{where} kept failing ({status}) after {tries} tries ({detail}): see its log"
        elif status == 401:
            text = f"{where} rejected the API key (401): check {API_KEY_ENV}"
        elif status == 403:
            text = f"{where} refused access (403) to model '{model}': check the key's permissions"
        elif status == 404:
            text = self._not_found_message()
        else:
            text = f"{where} refused the request ({status}): {detail}; check --model and the server"
        return ChatError(text, status=status)

    def _not_found_message(self) -> str:
        where, model = self.config.where(), self.config.model
        offered = self.models()
        if offered:
            choices = ", ".join(offered)
            return f"model '{model}' is not served at {where} (404): --model one of {choices}"
        return f"{where} has no model '{model}' (404): check --model, and --base-url ends in /v1"


STRUCTURED_MODES = ("json_schema", "json_object", "plain")
# the way of asking for JSON each server (where, model) took, for the rest of the process
_SERVER_MODES: dict[tuple[str, str], str] = {}
# words of a server error that blame the request's shape, not the server's state: such an error
# comes back the same on a retry (llama.cpp answers an unknown response_format with a 500)
_SHAPE_WORDS = re.compile(
    r"response_format|json_schema|json_object|schema|grammar|chat template|image_url|"
    r"image input|multimodal|vision|content part|unsupported|not supported|invalid",
    re.IGNORECASE,
)


# servers (where, model) that refused image parts: asked without them for the rest of the process
_TEXT_ONLY: set[tuple[str, str]] = set()
_IMAGE_WORDS = re.compile(
    r"image|multimodal|multi-modal|vision|content part|chat template|mmproj", re.IGNORECASE
)


def _has_images(messages: Sequence[Message]) -> bool:
    return any(
        isinstance(m.get("content"), list)
        and any(isinstance(p, dict) and p.get("type") == "image_url" for p in m["content"])
        for m in messages
    )


def _refuses_images(exc: ChatError) -> bool:
    status = exc.status or 0
    return (status in (400, 415, 422) or status >= 500) and bool(_IMAGE_WORDS.search(str(exc)))


def without_images(messages: Sequence[Message]) -> list[Message]:
    """The messages with their image parts dropped (text parts joined into one string)."""
    plain: list[Message] = []
    for message in messages:
        content = message.get("content")
        if isinstance(content, list):
            texts = [
                p.get("text", "")
                for p in content
                if isinstance(p, dict) and p.get("type") == "text"
            ]
            message = {**message, "content": "\n\n".join(t for t in texts if t)}
        plain.append(message)
    return plain


def _response_format(mode: str, schema: Mapping[str, Any], name: str) -> dict[str, Any] | None:
    if mode == "json_schema":
        return {
            "type": "json_schema",
            "json_schema": {"name": name, "strict": True, "schema": schema},
        }
    if mode == "json_object":
        return {"type": "json_object", "schema": dict(schema)}
    return None


def _names_the_request(exc: Exception) -> bool:
    return bool(_SHAPE_WORDS.search(_error_message(exc)))


def _refuses_format(exc: ChatError) -> bool:
    """Whether the server refused the way JSON was asked for (so another way may work)."""
    status = exc.status or 0
    return status in (400, 415, 422) or (status >= 500 and bool(_SHAPE_WORDS.search(str(exc))))


def _read_timeout(exc: Exception) -> bool:
    """Whether the time ran out while waiting for the answer, not for the connection (by the
    HTTP library's class name: the openai package may ship its own copy of httpx)."""
    cause = exc.__cause__ or exc.__context__
    return type(cause).__name__ == "ReadTimeout"


def _openai_module() -> Any:
    try:
        import openai
    except ImportError:
        raise BackendError("the openai package is not installed: pip install openai") from None
    return openai


def _error_body(exc: Exception) -> Mapping[str, Any]:
    body = getattr(exc, "body", None)
    if isinstance(body, Mapping):
        inner = body.get("error", body)
        return inner if isinstance(inner, Mapping) else {"message": str(inner)}
    return {}


def _error_code(exc: Exception) -> str | None:
    code = _error_body(exc).get("code") or getattr(exc, "code", None)
    return str(code) if code else None


def _error_message(exc: Exception) -> str:
    message = _error_body(exc).get("message")
    return str(message) if message else str(exc)
