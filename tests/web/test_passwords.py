from __future__ import annotations

import stat
from pathlib import Path

import pytest

from alignbot.errors import InputError
from alignbot.web.passwords import fingerprint, hash_password, verify_password
from alignbot.web.secret import load_or_create_secret
from alignbot.web.sessions import Session, SessionCodec


def test_scrypt_hash_is_salted_and_verifies() -> None:
    first, second = hash_password("correct horse"), hash_password("correct horse")
    assert first.startswith("scrypt$16384$8$1$")
    assert first != second  # a fresh salt each time
    assert verify_password("correct horse", first)
    assert verify_password("correct horse", second)
    assert not verify_password("correct hors", first)
    assert not verify_password("", first)


@pytest.mark.parametrize(
    "stored", [None, "", "plain", "md5$x$y", "scrypt$1$2$3$4", "scrypt$16384$8$1$!!$!!"]
)
def test_missing_or_malformed_hash_never_verifies(stored: str | None) -> None:
    assert not verify_password("anything at all", stored)


def test_cost_parameters_travel_with_the_hash() -> None:
    cheap = hash_password("a long password", n=2**10, r=4, p=1)
    assert cheap.split("$")[1:4] == ["1024", "4", "1"]
    assert verify_password("a long password", cheap)


@pytest.mark.parametrize("password", ["short", "x" * 2000])
def test_unreasonable_passwords_are_refused(password: str) -> None:
    with pytest.raises(InputError, match="password is too"):
        hash_password(password)


def test_fingerprint_changes_with_the_hash() -> None:
    assert fingerprint(hash_password("password one")) != fingerprint(hash_password("password one"))


def test_secret_is_made_once_with_mode_600(tmp_path: Path) -> None:
    key = load_or_create_secret(tmp_path)
    path = tmp_path / "web" / "secret"
    assert stat.S_IMODE(path.stat().st_mode) == 0o600
    assert stat.S_IMODE(path.parent.stat().st_mode) == 0o700
    assert len(key) == 128 and load_or_create_secret(tmp_path) == key


def test_a_loose_secret_file_is_tightened(tmp_path: Path) -> None:
    key = load_or_create_secret(tmp_path)
    path = tmp_path / "web" / "secret"
    path.chmod(0o644)
    assert load_or_create_secret(tmp_path) == key
    assert stat.S_IMODE(path.stat().st_mode) == 0o600


def test_session_cookie_is_signed_and_expires() -> None:
    codec = SessionCodec("k" * 64, max_age_s=60)
    session = Session.anonymous().signed_in("alice", "v1")
    cookie = codec.dumps(session)
    assert codec.loads(cookie) == session
    assert codec.loads(cookie[:-2] + ("AA" if not cookie.endswith("AA") else "BB")) is None
    assert SessionCodec("other" * 20, 60).loads(cookie) is None
    assert SessionCodec("k" * 64, max_age_s=-1).loads(cookie) is None
    assert codec.loads("") is None and codec.loads("garbage") is None


def test_signing_in_rotates_the_csrf_token() -> None:
    anonymous = Session.anonymous()
    signed = anonymous.signed_in("alice", "v")
    assert signed.csrf != anonymous.csrf and signed.member == "alice"
