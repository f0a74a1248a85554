"""``serve`` (the household web app) and ``member`` (who may sign in to it).

FastAPI and uvicorn are imported inside ``serve`` only, so ``alignbot --help`` stays fast and
the member commands work without the web extra.
"""

from __future__ import annotations

import ipaddress
import logging
import sys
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
        else:
            password = typer.prompt("Password", hide_input=True, confirmation_prompt=True)
        password.encode("utf-8")  # undecodable bytes arrive as lone surrogates
    except UnicodeError:
        raise InputError("the password is not UTF-8 text: type it again in UTF-8") from None
    return check_new_password(password)


@member_app.command("add")
def member_add(
    ctx: typer.Context,
    name: NameArg,
    household: Annotated[str, typer.Option("--household", help="The household.")] = "default",
    password_stdin: StdinOpt = False,
    annotator: Annotated[
        bool, typer.Option("--annotator", help="May review and edit the household's reminders.")
    ] = False,
    as_json: JsonOpt = False,
) -> None:
    """Add a member with a password (prompted, or --password-stdin)."""
    from alignbot.web.passwords import hash_password
    from alignbot.web.roles import Roles

    password = _read_password(password_stdin)
    with open_store(ctx.obj.home) as store:
        member = store.add_member(name, hash_password(password), household)
        Roles(store.home).set_annotator(member.name, annotator)
    if as_json:
        print_json({"name": member.name, "household": member.household, "annotator": annotator})
    else:
        role = ", annotator" if annotator else ""
        echo(f"added {member.name} (household {member.household}{role})")


@member_app.command("passwd")
def member_passwd(ctx: typer.Context, name: NameArg, password_stdin: StdinOpt = False) -> None:
    """Set a member's password; their signed-in sessions end."""
    from alignbot.web.passwords import hash_password

    with open_store(ctx.obj.home) as store:
        if store.member(name) is None:
            raise InputError(f"no member '{name}': add them with `alignbot member add {name}`")
        password = _read_password(password_stdin)
        store.set_password(name.strip(), hash_password(password))
    echo(f"password changed for {name.strip()}")


@member_app.command("annotator")
def member_annotator(
    ctx: typer.Context,
    name: NameArg,
    off: Annotated[bool, typer.Option("--off", help="Take the role away.")] = False,
) -> None:
    """Let a member review and edit their household's reminders (or stop, with --off)."""
    from alignbot.web.roles import Roles

    with open_store(ctx.obj.home) as store:
        if store.member(name) is None:
            raise InputError(f"no member '{name}': add them with `alignbot member add {name}`")
        Roles(store.home).set_annotator(name.strip(), not off)
    echo(f"{name.strip()} is {'no longer ' if off else ''}an annotator")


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
            }
            for m in store.members(household)
        ]
    if as_json:
        print_json(rows)
        return
    for row in rows:
        flags = [
            f
            for f, on in (("annotator", row["annotator"]), ("no password", not row["can_sign_in"]))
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
    try:
        import uvicorn

        from alignbot.web.app import create_app
        from alignbot.web.config import MIB, WebConfig
    except ImportError as error:
        raise InputError(
            f"the web app needs its extra ({error.name} is missing): pip install 'alignbot[web]'"
        ) from None
    if max_upload_mb <= 0:
        raise InputError("--max-upload-mb must be positive")
    options = backend_options(base_url, model, adapter, cues, planner)
    config = WebConfig(
        assistant=_assistant_config(cues, planner, interpreter, scope, options),
        max_upload_bytes=int(max_upload_mb * MIB),
        secure_cookies=secure_cookies,
        warm_up=True,  # the models load before the first request, not during it
    )
    app = create_app(ctx.obj.home, config)
    if not _is_loopback(host) and secure_cookies is not True:
        log.warning(
            "serving on %s over plain http: put it behind https (a reverse proxy) "
            "before the household uses it from other machines",
            host,
        )
    echo(f"alignbot: serving on http://{host}:{port} (Ctrl-C stops)", err=True)
    proxies = [p.strip() for p in (trust_proxy or "").split(",") if p.strip()]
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
