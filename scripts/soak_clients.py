#!/usr/bin/env python3
"""WebSocket clients for scripts/soak_live.sh (standard library only).

slow HOST PORT LOG: connects once and reads 4 kB a second, far slower than the pose lines come;
    logs the bytes it read.
reconnecting HOST PORT SECONDS LOG: connects, reads every message for SECONDS, disconnects and
    reconnects, until killed; logs per connection the messages received and the frames' gaps.
"""
import base64
import os
import socket
import sys
import time


def connect(host, port, receive_buffer=None):
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    if receive_buffer:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, receive_buffer)
    sock.connect((host, port))
    key = base64.b64encode(os.urandom(16)).decode()
    sock.sendall((f"GET / HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\n"
                  f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                  "Sec-WebSocket-Version: 13\r\n\r\n").encode())
    response = b""
    while b"\r\n\r\n" not in response:
        byte = sock.recv(1)
        if not byte:
            raise ConnectionError("closed during the handshake")
        response += byte
    if b" 101 " not in response.split(b"\r\n", 1)[0]:
        raise ConnectionError(response.decode(errors="replace"))
    return sock


def read_exactly(sock, count):
    data = b""
    while len(data) < count:
        chunk = sock.recv(count - len(data))
        if not chunk:
            raise ConnectionError("closed")
        data += chunk
    return data


def read_message(sock):
    """One server-to-client frame's payload (unmasked, unfragmented, as the server sends)."""
    header = read_exactly(sock, 2)
    length = header[1] & 0x7F
    if length == 126:
        length = int.from_bytes(read_exactly(sock, 2), "big")
    elif length == 127:
        length = int.from_bytes(read_exactly(sock, 8), "big")
    return header[0] & 0x0F, read_exactly(sock, length)


def slow(host, port, log_path):
    sock = connect(host, port, receive_buffer=4096)
    total = 0
    with open(log_path, "a") as log:
        while True:
            chunk = sock.recv(4096)
            if not chunk:
                print(f"{time.time():.1f} closed after {total} bytes", file=log, flush=True)
                return
            total += len(chunk)
            print(f"{time.time():.1f} read {total} bytes", file=log, flush=True)
            time.sleep(1.0)


def reconnecting(host, port, seconds, log_path):
    import json
    with open(log_path, "a") as log:
        while True:
            try:
                sock = connect(host, port)
            except OSError as e:
                print(f"{time.time():.1f} connect failed: {e}", file=log, flush=True)
                time.sleep(1.0)
                continue
            sock.settimeout(2.0)
            received, frames, end = 0, [], time.time() + seconds
            try:
                while time.time() < end:
                    opcode, payload = read_message(sock)
                    if opcode == 1:
                        received += 1
                        frames.append(json.loads(payload)["frame"])
            except (OSError, ConnectionError) as e:
                print(f"{time.time():.1f} connection ended: {e}", file=log, flush=True)
            sock.close()
            gaps = [b - a for a, b in zip(frames, frames[1:])]
            print(f"{time.time():.1f} connection: {received} messages, frames "
                  f"{frames[0] if frames else '-'}-{frames[-1] if frames else '-'}, "
                  f"largest frame gap {max(gaps) if gaps else 0}", file=log, flush=True)


if __name__ == "__main__":
    if sys.argv[1] == "slow":
        slow(sys.argv[2], int(sys.argv[3]), sys.argv[4])
    elif sys.argv[1] == "reconnecting":
        reconnecting(sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), sys.argv[5])
    else:
        sys.exit(__doc__)
