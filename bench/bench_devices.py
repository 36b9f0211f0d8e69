"""Input device benchmark (not a test).

1. Latency of head tracking, device to picture: a pose line written to a
   pseudo-terminal is read by the serial tracker's thread, posted on the
   scene's event bus, handled by the HeadTracking action on the main loop,
   and visible once the next frame is rendered and read back (headless EGL).
   p50 / p99 over 1000 events, from the event's arrival (the device thread
   parsed it) and from the write, side by side with the frame time alone.
2. Events per second the serial reader sustains on a pseudo-terminal, side
   by side with pyserial's own threaded LineReader (serial.threaded) feeding
   the same parser.

    PYTHONPATH=build/pydev python bench/bench_devices.py [--events 1000] [--lines 200000]
"""
from __future__ import annotations

import argparse
import os
import threading
import time

import numpy as np

import openflipper as of
from openflipper import devices as dv

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data", "meshes")


def percentiles(xs):
    a = np.asarray(xs) * 1e3
    return np.percentile(a, 50), np.percentile(a, 99)


def pty_pair():
    master, slave = os.openpty()
    return master, slave, os.ttyname(slave)


def latency(n_events: int, size: tuple[int, int]):
    scene = of.Scene()
    scene.load(os.path.join(DATA, "bunny.off"))
    view = scene.view(*size)
    view.camera.look_at((0, 0.1, 1), (0, 0.1, 0))
    view.view_all()
    screen = dv.Screen.from_size(0.52, 0.32)
    m = dv.Mapping()
    m.bind(dv.HeadTracking(screen=screen), device="tracker")
    m.attach(view)
    for _ in range(5):
        view.snapshot()
    frame = []
    for _ in range(200):
        t0 = time.perf_counter()
        view.snapshot()
        frame.append(time.perf_counter() - t0)

    master, slave, name = pty_pair()
    dev = dv.open("serial", name, name="tracker", wait=5)
    os.close(slave)
    dev.attach(scene)
    handled = []
    dv.subscribe(scene, lambda e: handled.append(e))
    from_arrival, from_write, changed = [], [], 0
    previous = view.snapshot()
    try:
        for i in range(n_events):
            x = 0.1 * np.sin(i * 0.05)
            line = dv.format_pose(i * 0.01, 0, (x, 0.02 * np.cos(i * 0.1), 0.6), (1, 0, 0, 0))
            t_write = time.monotonic()
            os.write(master, line.encode())
            while not handled:                      # the main loop: deliver queued events, then draw
                scene.process_events()
                if not handled:
                    time.sleep(0.0001)
            img = view.snapshot()                   # the next frame, rendered and read back
            t_seen = time.monotonic()
            e = handled.pop()
            from_arrival.append(t_seen - e.received)
            from_write.append(t_seen - t_write)
            changed += bool((img != previous).any())
            previous = img
    finally:
        dev.close()
        os.close(master)
    return frame, from_arrival, from_write, changed, dev.counters


def throughput(n_lines: int):
    lines = b"".join(dv.format_pose(i * 0.001, i % 4, (i * 1e-3, 0.5, -0.25), (0.7071, 0, 0.7071, 0)).encode()
                     for i in range(n_lines))

    def feed(master):
        view = memoryview(lines)
        while view:
            k = os.write(master, view[:65536])
            view = view[k:]

    def timed_feed(master, arrived: threading.Event) -> float:
        """Seconds from the first byte written until `arrived` is set (every line parsed)."""
        t0 = time.perf_counter()
        writer = threading.Thread(target=feed, args=(master,))
        writer.start()
        arrived.wait(120)
        elapsed = time.perf_counter() - t0
        writer.join()
        return elapsed

    # ours: the device thread reads, parses, filters nothing, queues
    master, slave, name = pty_pair()
    dev = dv.SerialTracker(name, queue_size=n_lines + 10)
    seen, all_seen = [0], threading.Event()

    def on_event(e):  # what the peer's handle_packet does: count, and say when all arrived
        seen[0] += 1
        if seen[0] == n_lines:
            all_seen.set()

    dev.add_listener(on_event)
    dev.open(wait=5)
    os.close(slave)
    ours = timed_feed(master, all_seen)
    got = dev.counters.get("events", 0)
    dev.close()
    os.close(master)

    # peer: pyserial's ReaderThread + LineReader handing each line to the same parser
    import serial
    import serial.threaded

    count = [0]
    done = threading.Event()

    class Lines(serial.threaded.LineReader):
        TERMINATOR = b"\n"

        def handle_packet(self, packet):
            dv.parse_line(packet)
            count[0] += 1
            if count[0] == n_lines:
                done.set()

    master, slave, name = pty_pair()
    port = serial.serial_for_url(name, baudrate=115200, timeout=0.1)
    os.close(slave)
    with serial.threaded.ReaderThread(port, Lines):
        peer = timed_feed(master, done)
    os.close(master)
    return got / ours, count[0] / peer, got, count[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--events", type=int, default=1000)
    ap.add_argument("--lines", type=int, default=200_000)
    ap.add_argument("--size", default="640x480")
    args = ap.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    print(f"load average before: {' '.join(f'{v:.2f}' for v in os.getloadavg())} on {os.cpu_count()} cores")

    frame, arrival, write, changed, counters = latency(args.events, size)
    f50, f99 = percentiles(frame)
    a50, a99 = percentiles(arrival)
    w50, w99 = percentiles(write)
    print(f"\nhead tracking, {args.events} pose events, bunny.off at {size[0]}x{size[1]} (headless EGL):")
    print(f"  frame (render + read back) alone  p50 {f50:7.2f} ms   p99 {f99:7.2f} ms")
    print(f"  event arrival -> frame visible    p50 {a50:7.2f} ms   p99 {a99:7.2f} ms   "
          f"({a50 / f50:.2f}x / {a99 / f99:.2f}x the frame time)")
    print(f"  line written -> frame visible     p50 {w50:7.2f} ms   p99 {w99:7.2f} ms   "
          f"({w50 / f50:.2f}x / {w99 / f99:.2f}x the frame time)")
    print(f"  frames that changed: {changed} of {args.events}; device counters {counters}")

    ours, peer, n_ours, n_peer = throughput(args.lines)
    print(f"\nserial reader, {args.lines} pose lines through a pseudo-terminal:")
    print(f"  ours (SerialTracker thread: read, parse, queue)      {ours:10.0f} events/s  ({n_ours} events)")
    print(f"  pyserial ReaderThread + LineReader, same parser      {peer:10.0f} events/s  ({n_peer} lines)")
    print(f"  ratio ours / pyserial's                              {ours / peer:10.2f}")
    print(f"\nload average after: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")


if __name__ == "__main__":
    main()
