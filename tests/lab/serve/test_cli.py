"""``navlab serve`` refuses bad input with one line and a non-zero exit, before loading any model."""

from __future__ import annotations

import socket

import pytest

from lab.cli import main
from tests.lab.serve.helpers import TOKEN


def _one_line(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and len(err.splitlines()) == 1, err
    return err


def test_no_token(monkeypatch, capsys):
    monkeypatch.delenv("NAVLAB_TOKEN", raising=False)
    assert main(["serve"]) == 2
    assert "NAVLAB_TOKEN" in _one_line(capsys)


def test_short_token_and_missing_token_file(monkeypatch, capsys, tmp_path):
    monkeypatch.setenv("NAVLAB_TOKEN", "1234")
    assert main(["serve"]) == 2
    assert "at least 16" in _one_line(capsys)
    assert main(["serve", "--token-file", str(tmp_path / "nope")]) == 2
    assert "cannot read token file" in _one_line(capsys)


def test_missing_checkpoint(monkeypatch, capsys, tmp_path):
    monkeypatch.setenv("NAVLAB_TOKEN", TOKEN)
    assert main(["serve", "--checkpoint", str(tmp_path)]) == 2
    assert "--checkpoint" in _one_line(capsys)


def test_port_in_use(monkeypatch, capsys):
    monkeypatch.setenv("NAVLAB_TOKEN", TOKEN)
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        assert main(["serve", "--port", str(port)]) == 1
    assert "address already in use" in _one_line(capsys)


@pytest.mark.parametrize(
    "args", [["--port", "70000"], ["--max-sessions", "0"], ["--checkpoint", "a", "--preset", "tiny"]]
)
def test_bad_arguments_exit_2(args, capsys):
    assert main(["serve", *args]) == 2
    assert "error:" in capsys.readouterr().err
