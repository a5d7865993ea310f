"""``ikgen show`` without -o: the page served on localhost and opened in the browser."""

from __future__ import annotations

import contextlib
import http.server
import webbrowser
from collections.abc import Callable


def serve(page: str, announce: Callable[[str], None], host: str = "127.0.0.1") -> None:
    """Serve ``page`` at / on a free port of ``host`` until interrupted; open it in the browser
    (where one is configured) and ``announce`` its address."""
    body = page.encode("utf-8")

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self) -> None:  # noqa: N802 (the http.server name)
            found = self.path.split("?")[0] in ("/", "/index.html")
            self.send_response(200 if found else 404)
            self.send_header("Content-Type", "text/html; charset=utf-8")
            self.send_header("Content-Length", str(len(body) if found else 0))
            self.end_headers()
            if found:
                self.wfile.write(body)

        def log_message(self, *args) -> None:  # quiet: the terminal shows the address only
            pass

    with http.server.ThreadingHTTPServer((host, 0), Handler) as server:
        url = f"http://{host}:{server.server_address[1]}/"
        announce(url)
        with contextlib.suppress(Exception):  # no browser (a server, CI): the address is printed
            webbrowser.open(url)
        with contextlib.suppress(KeyboardInterrupt):
            server.serve_forever()
