"""``serve`` (the household web app) and ``member`` (who may sign in to it).

FastAPI and uvicorn are imported inside ``serve`` only, so ``alignbot --help`` stays fast and
the member commands work without the web extra.
"""

from __future__ import annotations

import errno
import ipaddress
import logging
import math
import os
import re
import socket
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from alignbot.cli.common import backend_options, echo, open_store, print_json
from alignbot.errors import InputError

if TYPE_CHECKING:
    from alignbot.dialogue.session import AssistantConfig

log = logging.getLogger(__name__)

member_app = typer.Typer(help="Household members who sign in to the web app.", no_args_is_help=True)
NameArg = Annotated[str, typer.Argument(help="The member's name (what they sign in with).")]
StdinOpt = Annotated[
    bool,
    typer.Option(
        "--password-stdin", help="Read the password from the first line of standard input."
    ),
]
JsonOpt = Annotated[bool, typer.Option("--json", help="Machine output.")]


def _read_password(from_stdin: bool) -> str:
    from alignbot.web.passwords import check_new_password

    try:
        if from_stdin:
            line = sys.stdin.readline()
            if not line:
                raise InputError("--password-stdin: standard input is empty; pipe the password in")
            password = line.rstrip("\r\n")
        elif not _terminal_available():
            raise InputError("no terminal to ask for a password: pipe it with --password-stdin")
        else:
            password = typer.prompt("Password", hide_input=True, confirmation_prompt=True)
        password.encode("utf-8")  # undecodable bytes arrive as lone surrogates
    except UnicodeError:
        raise InputError("the password is not UTF-8 text: type it again in UTF-8") from None
    return check_new_password(password)


def _terminal_available() -> bool:
    """Whether a hidden prompt can work: getpass reads /dev/tty, and without one it falls back
    to stdin with warnings and the password echoed."""
    try:
        os.close(os.open("/dev/tty", os.O_RDWR | os.O_NOCTTY))
    except OSError:
        return False
    return True


@member_app.command("add")
def member_add(
    ctx: typer.Context,
    name: NameArg,
    household: Annotated[str, typer.Option("--household", help="The household.")] = "default",
    password_stdin: StdinOpt = False,
    annotator: Annotated[
        bool, typer.Option("--annotator", help="May review and edit the household's reminders.")
    ] = False,
    child: Annotated[
        bool, typer.Option("--child", help="A child: nothing hazardous is ever handed to them.")
    ] = False,
    as_json: JsonOpt = False,
) -> None:
    """Add a member with a password (prompted, or --password-stdin)."""
    from alignbot.inputs import identifier
    from alignbot.web.passwords import hash_password
    from alignbot.web.roles import Roles

    identifier(name, "the user name")  # a bad name is refused before the password is asked
    identifier(household, "the household")
    password = _read_password(password_stdin)
    with open_store(ctx.obj.home) as store:
        member = store.add_member(name, hash_password(password), household)
        Roles(store.home).set_annotator(member.name, annotator)
        if child:
            store.set_child(member.name, True)
    if as_json:
        print_json(
            {
                "name": member.name,
                "household": member.household,
                "annotator": annotator,
                "child": child,
            }
        )
    else:
        role = (", annotator" if annotator else "") + (", child" if child else "")
        echo(f"added {member.name} (household {member.household}{role})")


@member_app.command("passwd")
def member_passwd(ctx: typer.Context, name: NameArg, password_stdin: StdinOpt = False) -> None:
    """Set a member's password; their signed-in sessions end."""
    from alignbot.web.passwords import hash_password

    with open_store(ctx.obj.home) as store:
        member = store.member(name)
        if member is None:
            raise InputError(f"no member '{name}': add them with `alignbot member add {name}`")
        password = _read_password(password_stdin)
        store.set_password(member.name, hash_password(password))
    echo(f"password changed for {member.name}")


@member_app.command("annotator")
def member_annotator(
    ctx: typer.Context,
    name: NameArg,
    off: Annotated[bool, typer.Option("--off", help="Take the role away.")] = False,
) -> None:
    """Let a member review and edit their household's reminders (or stop, with --off)."""
    from alignbot.web.roles import Roles

    with open_store(ctx.obj.home) as store:
        member = store.member(name)
        if member is None:
            raise InputError(f"no member '{name}': add them with `alignbot member add {name}`")
        Roles(store.home).set_annotator(member.name, not off)
    echo(f"{member.name} is {'no longer ' if off else ''}an annotator")


@member_app.command("child")
def member_child(
    ctx: typer.Context,
    name: NameArg,
    off: Annotated[bool, typer.Option("--off", help="They are no longer a child.")] = False,
) -> None:
    """Mark a member as a child: no plan for them, or naming them, hands over anything
    hazardous (or, with --off, take the mark away). No password is needed."""
    with open_store(ctx.obj.home) as store:
        if store.member(name) is None:  # a typo must not add a member without a password
            raise InputError(f"no member '{name}': add them with `alignbot member add {name}`")
        member = store.set_child(name, not off)
    echo(f"{member.name} is {'no longer ' if off else ''}marked as a child")


@member_app.command("list")
def member_list(
    ctx: typer.Context,
    household: Annotated[str | None, typer.Option("--household", help="Only this one.")] = None,
    as_json: JsonOpt = False,
) -> None:
    """List the members (never their password hashes)."""
    from alignbot.web.roles import Roles

    with open_store(ctx.obj.home) as store:
        annotators = Roles(store.home).annotators()
        rows = [
            {
                "name": m.name,
                "household": m.household,
                "can_sign_in": m.password_hash is not None,
                "annotator": m.name in annotators,
                "child": m.child,
            }
            for m in store.members(household)
        ]
    if as_json:
        print_json(rows)
        return
    for row in rows:
        flags = [
            f
            for f, on in (
                ("annotator", row["annotator"]),
                ("child", row["child"]),
                ("no password", not row["can_sign_in"]),
            )
            if on
        ]
        echo(f"{row['name']:<20} {row['household']:<16} {', '.join(flags)}".rstrip())


def _assistant_config(
    cues: str, planner: str, interpreter: str, scope: str, options: dict[str, dict[str, object]]
) -> AssistantConfig:
    from alignbot.dialogue.session import AssistantConfig
    from alignbot.retrieval.config import RetrievalConfig

    if scope not in ("user", "household"):
        raise InputError(f"--scope must be user or household, not {scope!r}")
    return AssistantConfig(
        cues=cues,
        planner=planner,
        interpreter=interpreter,
        retrieval=RetrievalConfig(scope=scope),
        backend_options=options,
    )


MAX_UPLOAD_MB = 100.0
_HOST_LABEL = re.compile(r"^(?!-)[A-Za-z0-9-]{1,63}(?<!-)$")


def _check_upload_mb(value: float) -> float:
    if not math.isfinite(value) or not 0 < value <= MAX_UPLOAD_MB:
        raise InputError(
            f"--max-upload-mb must be a finite number above 0 and at most {MAX_UPLOAD_MB:g}"
        )
    return value


def _check_port(port: int) -> int:
    if not 0 <= port <= 65535:
        raise InputError(f"--port must be 1 to 65535 (0 picks any free port), not {port}")
    return port


def _check_bind(host: str, port: int) -> None:
    """Bind (and let go of) the address before the slow warm-up: a port in use is one line
    now, not uvicorn's error after the models have loaded."""
    try:
        family, kind, proto, _, address = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)[0]
        sock = socket.socket(family, kind, proto)
    except OSError as error:
        raise InputError(f"--host {host} cannot be used ({error.strerror or error})") from None
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as uvicorn does
        sock.bind(address)
    except OSError as error:
        sock.close()
        if error.errno == errno.EADDRINUSE:
            raise InputError(
                f"port {port} on {host} is already in use: stop what listens there, or give "
                "another --port"
            ) from None
        raise InputError(f"cannot listen on {host}:{port} ({error.strerror})") from None
    sock.close()


def _check_host(host: str) -> str:
    """An IP address or a host name (RFC 1123 labels); nothing is looked up here."""
    try:
        ipaddress.ip_address(host)
        return host
    except ValueError:
        pass
    labels = host.rstrip(".").split(".")
    numeric = all(label.isdigit() for label in labels)
    if not host or len(host) > 253 or numeric or not all(map(_HOST_LABEL.match, labels)):
        raise InputError(
            f"--host {host!r} is not an IP address or host name: give e.g. 127.0.0.1 or 0.0.0.0"
        )
    return host


def _check_proxies(trust_proxy: str | None) -> list[str]:
    if trust_proxy is None:
        return []
    proxies = [p.strip() for p in trust_proxy.split(",") if p.strip()]
    if not proxies:
        raise InputError("--trust-proxy is empty: give the proxy's address, e.g. 127.0.0.1")
    for proxy in proxies:
        if proxy == "*":
            continue
        try:
            ipaddress.ip_network(proxy, strict=False)
        except ValueError:
            raise InputError(
                f"--trust-proxy {proxy!r} is not an IP address or network: "
                "give e.g. 127.0.0.1 or 10.0.0.0/8"
            ) from None
    return proxies


def _check_backends(cues: str, planner: str, interpreter: str) -> None:
    """Unknown backend names are refused at start-up, not on every member's first plan."""
    from alignbot.cues.base import CUE_GENERATORS
    from alignbot.planning.base import PLANNERS
    from alignbot.reminders.base import INTERPRETERS

    for flag, registry, name in (
        ("--cues", CUE_GENERATORS, cues),
        ("--planner", PLANNERS, planner),
        ("--interpreter", INTERPRETERS, interpreter),
    ):
        if name not in registry.names():
            choices = ", ".join(registry.names())
            raise InputError(f"{flag} {name!r}: unknown {registry.kind}; choose one of: {choices}")


def _check_adapter(cues: str, adapter: str | None) -> None:
    """A missing or empty --adapter for --cues llava is the server's setup, refused at
    start-up: otherwise every member's plan would answer 400 as if it were their mistake."""
    if cues != "llava":
        return
    if adapter is None:
        raise InputError("--cues llava needs --adapter ADAPTER (from `alignbot train`)")
    folder = Path(adapter).expanduser()
    if not folder.is_dir():
        raise InputError(f"--adapter {folder} is not a folder: give the --out of `alignbot train`")
    if not (folder / "adapter_config.json").is_file():
        raise InputError(
            f"--adapter {folder} holds no adapter (adapter_config.json): "
            "train one with `alignbot train --data DIR --out ADAPTER`"
        )


def _is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def serve(
    ctx: typer.Context,
    host: Annotated[str, typer.Option("--host", help="Address to listen on.")] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port", help="Port to listen on.")] = 8000,
    cues: Annotated[str, typer.Option("--cues", help="Cue generator.")] = "memory",
    planner: Annotated[str, typer.Option("--planner", help="Planner.")] = "symbolic",
    interpreter: Annotated[str, typer.Option("--interpreter", help="Reminder reader.")] = "offline",
    scope: Annotated[str, typer.Option("--scope", help="Cases: user or household.")] = "user",
    base_url: Annotated[str | None, typer.Option("--base-url", help="Model server URL.")] = None,
    model: Annotated[str | None, typer.Option("--model", help="Model name.")] = None,
    adapter: Annotated[str | None, typer.Option("--adapter", help="LoRA adapter dir.")] = None,
    max_upload_mb: Annotated[float, typer.Option("--max-upload-mb", help="Image limit.")] = 5.0,
    secure_cookies: Annotated[
        bool | None,
        typer.Option(
            "--secure-cookies/--no-secure-cookies",
            help="Force the cookie's Secure flag (default: when the request is https).",
        ),
    ] = None,
    trust_proxy: Annotated[
        str | None,
        typer.Option(
            "--trust-proxy",
            help="Addresses of a reverse proxy whose X-Forwarded-For/-Proto are believed "
            "(comma-separated, e.g. 127.0.0.1). Default: none, the peer address counts.",
        ),
    ] = None,
) -> None:
    """Serve the household web app (sign in, plan, correct, approve, review, export)."""
    _check_upload_mb(max_upload_mb)
    _check_port(port)
    _check_host(host)
    proxies = _check_proxies(trust_proxy)
    _check_backends(cues, planner, interpreter)
    _check_adapter(cues, adapter)
    try:
        import uvicorn

        from alignbot.web.app import create_app
        from alignbot.web.config import MIB, WebConfig
    except ImportError as error:
        raise InputError(
            f"the web app needs its extra ({error.name} is missing): pip install 'alignbot[web]'"
        ) from None
    options = backend_options(base_url, model, adapter, cues, planner)
    config = WebConfig(
        assistant=_assistant_config(cues, planner, interpreter, scope, options),
        max_upload_bytes=int(max_upload_mb * MIB),
        secure_cookies=secure_cookies,
        warm_up=True,  # the models load before the first request, not during it
    )
    _check_bind(host, port)
    app = create_app(ctx.obj.home, config)
    if not _is_loopback(host) and secure_cookies is not True:
        log.warning(
            "serving on %s over plain http: put it behind https (a reverse proxy) "
            "before the household uses it from other machines",
            host,
        )
    echo(f"alignbot: serving on http://{host}:{port} (Ctrl-C stops)", err=True)
    uvicorn.run(
        app,
        host=host,
        port=port,
        proxy_headers=bool(proxies),  # a client could otherwise pick its own address
        forwarded_allow_ips=proxies or None,
        server_header=False,
        log_level="info",
    )


def register(app: typer.Typer) -> None:
    app.command()(serve)
    app.add_typer(member_app, name="member")
