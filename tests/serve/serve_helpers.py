"""Constants and helpers of the service tests (a module of its own: every test folder has a conftest)."""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
SAMPLE = REPO / "shapegrasp" / "data" / "sample"
# a fake key in the server's environment: no answer may ever contain it
FAKE_KEY_VAR, FAKE_KEY = "SHAPEGRASP_TEST_API_KEY", "sk-test-serve-0123456789abcdef"
LIMIT_MB = 3.0
MAX_PIXELS = 2_000_000


def sample_request(**extra):
    """The bundled sample's frame and request, as GraspClient.grasp arguments."""
    req = json.loads((SAMPLE / "request.json").read_text())
    return {"rgb": SAMPLE / "rgb.png", "depth": SAMPLE / "depth.png", "camera": SAMPLE / "camera.json",
            "in_points": req["in_points"], "object": req["object"], "task": req["task"], **extra}


class Tripwire:
    """A TCP listener on 127.0.0.1 that counts the connections made to it. The service under test
    gets it as every proxy and API base URL, so any outbound connection a request could cause
    (an LLM backend, a download) lands here instead of leaving the machine, and is counted."""

    def __init__(self) -> None:
        import socket
        import threading

        self.sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(16)
        self.sock.settimeout(0.2)
        self.port = self.sock.getsockname()[1]
        self.url = f"http://127.0.0.1:{self.port}"
        self.connections = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._serve, daemon=True)
        self._thread.start()

    def _serve(self) -> None:
        import socket

        while not self._stop.is_set():
            try:
                conn, _ = self.sock.accept()
            except (socket.timeout, OSError):
                continue
            self.connections += 1
            conn.close()

    def env(self) -> dict[str, str]:
        names = ("HTTP_PROXY", "HTTPS_PROXY", "ALL_PROXY", "http_proxy", "https_proxy", "all_proxy",
                 "OPENAI_BASE_URL", "OPENAI_API_BASE", "ANTHROPIC_BASE_URL", "HF_ENDPOINT")
        return {**{n: self.url for n in names}, "NO_PROXY": "", "no_proxy": ""}

    def close(self) -> None:
        self._stop.set()
        self._thread.join(2)
        self.sock.close()
