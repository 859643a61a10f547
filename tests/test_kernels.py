"""Kernels started by the tests and the course's tools talk over Unix sockets
(quatlesson/course/kernels.py): none can lose a TCP port to another process while starting,
as one did in CI ("Address already in use", then "Kernel didn't respond in 60 seconds")."""

from __future__ import annotations

import json
from pathlib import Path

import nbformat
import nbval.kernel
from nbclient import NotebookClient

from quatlesson.course.kernels import UnixSocketKernelManager


def test_a_notebook_runs_in_a_kernel_on_unix_sockets_and_leaves_no_folder():
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("print(6 * 7)")])
    client = NotebookClient(
        notebook, kernel_name="python3", kernel_manager_class=UnixSocketKernelManager
    )
    with client.setup_kernel():
        manager = client.km
        connection = json.loads(Path(manager.connection_file).read_text())
        sockets = sorted(path.name for path in Path(manager.socket_folder).iterdir())
        client.execute_cell(notebook.cells[0], 0)
    assert connection["transport"] == "ipc"
    assert connection["ip"] == str(Path(manager.socket_folder) / "kernel")
    assert "kernel-1" in sockets and "connection.json" in sockets
    assert notebook.cells[0].outputs[0]["text"] == "42\n"
    assert not Path(manager.socket_folder).exists()


def test_two_kernel_managers_get_folders_of_their_own():
    first, second = UnixSocketKernelManager(), UnixSocketKernelManager()
    try:
        assert first.socket_folder != second.socket_folder
        assert first.ip != second.ip
    finally:
        for manager in (first, second):
            Path(manager.socket_folder).rmdir()


def test_nbval_starts_its_kernels_on_unix_sockets():
    """conftest.py gives nbval the class, for the notebooks' own cells (pytest --nbval)."""
    manager, client = nbval.kernel.start_new_kernel(kernel_name="python3")
    try:
        assert manager.transport == "ipc"
        assert Path(manager.connection_file).parent == Path(manager.socket_folder)
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)
    assert not Path(manager.socket_folder).exists()
