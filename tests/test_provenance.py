"""The commit stored with every result: "-dirty" when the code differs from it, but not when only
the workflow's own tracked outputs (paper/) do."""
import shutil
import subprocess

import pytest

from dlsm.provenance import commit_of

pytestmark = pytest.mark.skipif(shutil.which("git") is None, reason="needs git")


def git(repo, *args):
    return subprocess.run(["git", *args], cwd=repo, check=True, capture_output=True,
                          text=True).stdout.strip()


def test_dirty_only_for_changes_outside_the_workflow_outputs(tmp_path):
    repo = tmp_path / "repo"
    (repo / "core").mkdir(parents=True)
    (repo / "paper").mkdir()
    (repo / "core" / "model.cpp").write_text("int x;\n")
    (repo / "paper" / "report.md").write_text("old\n")
    git(repo, "init", "-q")
    git(repo, "add", "-A")
    git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "c")
    head = git(repo, "rev-parse", "HEAD")
    assert commit_of(repo / "core") == head
    (repo / "paper" / "report.md").write_text("new\n")  # the workflow rewrote its report
    (repo / "scratch.txt").write_text("untracked\n")
    assert commit_of(repo / "core") == head
    (repo / "core" / "model.cpp").write_text("int y;\n")  # the code changed
    assert commit_of(repo / "core") == head + "-dirty"
    assert commit_of(tmp_path) is None  # not a checkout
