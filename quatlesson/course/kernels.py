"""A kernel that talks over Unix sockets, for running notebooks without a TCP port race.

A Jupyter kernel usually listens on five TCP ports of localhost. Its manager finds them
free by opening and closing a socket on each, and the kernel then binds them a moment
later; in that moment another process (another kernel starting, any connection made on
the machine) may take one, and the kernel dies with "Address already in use". With many
notebooks run side by side, as ``make test`` does, that happens now and then (it failed a
CI run once, in 2026-12). Unix sockets are files in a folder of the kernel's own, so no
other process can take them.

Used by the tools that run notebooks (tools/execute_notebooks.py, ``make solutions``)
and by the tests (tests/conftest.py gives it to nbval too). The grader's kernels
(:mod:`quatlesson.course.grade_kernel`) use Unix sockets as well, in their scratch folder.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from jupyter_client.manager import KernelManager
from jupyter_client.utils import run_sync
from traitlets import CaselessStrEnum, Unicode, default


class UnixSocketKernelManager(KernelManager):
    """A kernel manager whose kernel listens on Unix sockets, in a new folder of its own
    that shutting the kernel down removes.

    Use it wherever a kernel manager class is asked for, e.g.
    ``NotebookClient(notebook, kernel_manager_class=UnixSocketKernelManager)``.

    Examples
    --------
    >>> manager = UnixSocketKernelManager(kernel_name="python3")
    >>> manager.transport
    'ipc'
    >>> Path(manager.ip).parent == Path(manager.connection_file).parent
    True
    >>> Path(manager.socket_folder).name.startswith("quatlesson-kernel-")
    True
    >>> shutil.rmtree(manager.socket_folder)
    """

    transport = CaselessStrEnum(["tcp", "ipc"], default_value="ipc", config=True)
    socket_folder = Unicode(help="The folder of the kernel's sockets and connection file.")

    @default("socket_folder")
    def _new_socket_folder(self) -> str:
        return tempfile.mkdtemp(prefix="quatlesson-kernel-")

    @default("connection_file")
    def _connection_file_in_socket_folder(self) -> str:
        return str(Path(self.socket_folder) / "connection.json")

    @default("ip")
    def _sockets_in_socket_folder(self) -> str:
        # The sockets are the files kernel-1 ... kernel-5 of the folder.
        return str(Path(self.socket_folder) / "kernel")

    async def _async_cleanup_resources(self, restart: bool = False) -> None:
        await super()._async_cleanup_resources(restart=restart)
        if not restart:
            shutil.rmtree(self.socket_folder, ignore_errors=True)

    cleanup_resources = run_sync(_async_cleanup_resources)
