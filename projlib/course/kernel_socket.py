"""The kernel websocket of jupyter-server and Voilà, with Nagle's algorithm off.

jupyter-server writes each kernel message to the browser's websocket as it comes, but leaves
the socket's TCP_NODELAY off.  A small message written while an earlier one is not yet
acknowledged then waits for the acknowledgement, which the browser's TCP delays by up to
40 ms (Linux's delayed ACK): a slider's change gets its kernel ``busy`` at once, and its
``echo_update`` and ``idle`` 40-45 ms later, together with the next picture.  ipywidgets
sends a control's next value only after that ``idle``, so every value of a drag, and the
released one, waited for it (``benchmarks/kernel_socket_bench.py``: 44 ms against 1 ms).

:class:`NoDelayKernelWebsocketConnection` is jupyter-server's own connection class with
TCP_NODELAY set once the websocket is open; the course's server profiles select it
(``ServerApp.kernel_websocket_connection_class`` in jupyter/student/jupyter_server_config.json,
``Voila.kernel_websocket_connection_class`` in jupyter/present/voila.json, binder/postBuild).
"""

from jupyter_server.services.kernels.connection.channels import ZMQChannelsWebsocketConnection

__all__ = ["NoDelayKernelWebsocketConnection", "CLASS_NAME"]

#: The configuration value naming the class.
CLASS_NAME = "projlib.course.kernel_socket.NoDelayKernelWebsocketConnection"


class NoDelayKernelWebsocketConnection(ZMQChannelsWebsocketConnection):
    """``ZMQChannelsWebsocketConnection`` whose websocket sends each message at once."""

    def connect(self):
        self.websocket_handler.set_nodelay(True)
        return super().connect()
