"""The one checkpoint reader on damaged files and missing devices: one sentence naming the file and
what to do, before anything is unpickled; the commands print it as their one error line."""

from __future__ import annotations

import os
import zipfile

import pytest
import torch

from etsac.checkpoint import CheckpointError, device_problem, read_checkpoint
from etsac.command_line import run_cli
from etsac.evaluate import main
from tests.run_files import write_checkpoint


@pytest.fixture(scope="module")
def good(tmp_path_factory):
    path = tmp_path_factory.mktemp("good") / "latest.pt"
    write_checkpoint(path)
    return path


def damaged(folder, good, kind):
    path = folder / "checkpoints" / "latest.pt"
    path.parent.mkdir(parents=True)
    data = good.read_bytes()
    if kind == "truncated":
        path.write_bytes(data[: len(data) // 2])
    elif kind == "random":
        path.write_bytes(bytes([0x19]) + os.urandom(4000))
    elif kind == "text":
        path.write_text("step,return\n0,1.5\n")
    else:
        path.write_bytes(b"")
    return path


@pytest.mark.parametrize(
    "kind, clause",
    [
        ("truncated", "is truncated or damaged (an incomplete zip archive of"),
        ("random", "is not a checkpoint (4001 bytes that are neither a zip archive nor a pickle"),
        ("text", "is a text file, not a checkpoint"),
        ("empty", "is empty (0 bytes)"),
    ],
)
def test_a_damaged_file_is_named_with_what_to_do(kind, clause, good, tmp_path):
    path = damaged(tmp_path, good, kind)
    with pytest.raises(CheckpointError) as caught:
        read_checkpoint(path)
    message = str(caught.value)
    assert message.startswith(f"checkpoint '{path}' {clause}") and "copy it again" in message
    assert "\n" not in message and "Errno" not in message and "load key" not in message


def test_a_damaged_archive_member_is_one_sentence_too(good, tmp_path):
    path = tmp_path / "bad_member.pt"
    with zipfile.ZipFile(good) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            dst.writestr(item, data if not item.filename.endswith("data.pkl") else b"\x80\x02junk")
    with pytest.raises(CheckpointError, match=r"is damaged and cannot be read \(.*\): copy it again"):
        read_checkpoint(path)


def test_evaluate_prints_the_damage_as_one_line(good, tmp_path, capsys):
    damaged(tmp_path / "run", good, "truncated")
    assert run_cli(main, [f"run={tmp_path / 'run'}", "episodes=2"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "latest.pt' is truncated or damaged" in err
    assert not (tmp_path / "run" / "evaluation").exists()


def test_a_missing_gpu_is_said_before_any_work(good, tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    assert "no CUDA GPU is available here" in device_problem("cuda")
    with pytest.raises(CheckpointError, match=rf"cannot load checkpoint '{good}' onto device=cuda: no CUDA GPU"):
        read_checkpoint(good, device="cuda")
    out = tmp_path / "apf"
    code = run_cli(main, ["policy=apf", "scenario=static2d", "device=cuda", f"out={out}"])
    err = capsys.readouterr().err
    assert code == 2 and err == (
        "error: device=cuda cannot be used: no CUDA GPU is available here "
        "(torch.cuda.is_available() is False); use device=cpu.\n"
    )
    assert not out.exists() and "map_location" not in err


def test_devices_torch_does_not_know_or_this_machine_lacks():
    assert device_problem("cpu") is None
    assert device_problem("tpu") == "'tpu' is not a torch device (cpu, cuda, cuda:<k>, mps)"
    if torch.cuda.is_available():
        assert "CUDA GPU" in device_problem(f"cuda:{torch.cuda.device_count()}")


def test_plot_trajectory_says_a_missing_gpu_before_the_episode(tmp_path, capsys, monkeypatch):
    from etsac.plot import main as plot_main

    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    out = tmp_path / "t.png"
    assert run_cli(plot_main, ["trajectory", "policy=apf", "scenario=static2d", "device=cuda", f"out={out}"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: device=cuda cannot be used: no CUDA GPU is available here") and err.count("\n") == 1
    assert not out.exists()
