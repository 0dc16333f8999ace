"""The SliceCast plugin's tests in ParaView, and its bench: runs render.py under pvbatch
(mpiexec with 1 to 3 ranks) or as the client of a pvserver, and checks what comes out.

  check.py agree   --data X.vti --scene mri [--shade] [--crop] [--ranks 1 2 3]
      each multi-rank image agrees with the one-rank image to --floor dB (50), and each rank
      drew only its own piece: one piece per rank, together the whole extent, none the whole
  check.py order   [--ranks 2 3]
      the Wavelet coloured by rank, seen along the axis it is split on from both sides: the
      piece nearest the eye covers the others (visibility order)
  check.py server  --data X.vti --scene mri
      pvserver under mpiexec -n 2 with a python3 client, and a pvpython one where it can run
      (root, in a mount namespace of its own), gives pvbatch -n 2's image
  check.py gui
      the paraview application (Qt) loads the plugin and draws the Wavelet with it
  check.py bench   --data X.vti --scene ct [--ranks 1 2 3] [--frames 10]
      ms per frame at each rank count, SliceCast beside ParaView's CPU ray caster

Common options: --plugin SliceCast.so, --work DIR (images and logs), and the environment that
pvbatch needs (PYTHONPATH with ParaView's Python; a DISPLAY, for Debian's ParaView is built for
X). A run that fails only because it could not reach the X server is run again (at
most six times); any other failure is a failure. A run that hangs (120 s) has the stacks of its
processes printed (gdb) before it is killed.
"""

import argparse
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import pngimage  # noqa: E402

RENDER = os.path.join(HERE, "render.py")
MPIEXEC = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "-x", "DISPLAY", "-x",
           "PYTHONPATH"]
# What a run that could not reach the X server prints: a window that could not connect, or a
# rank whose probe of the display failed, which renders without remote rendering (its ranks
# can then hang). Under an Xvfb that resets when its last client leaves (without -noreset,
# as scripts/setup.sh's XVFB_SERVER_ARGS explains), 3 pvbatch runs of 30 failed so; with
# -noreset none has been seen. Six tries stay, for an Xvfb started without it.
X_FAILURES = ("bad X server connection",
              "require remote rendering which, however, is not available")
ATTEMPTS = 6


def reached_no_x_server(output):
    """Whether a run's output says that it, or one of its ranks, could not reach the X server."""
    return any(failure in output for failure in X_FAILURES)


def log(message):
    print("check.py: " + message, flush=True)


def dump_stacks(group):
    """Prints the stack of every thread of every process in process group `group` (a run that
    hung: mpiexec, its ranks and what they started), with gdb where it is installed, so that a
    hang that does not come again still says where each rank waited."""
    try:
        listing = subprocess.run(["ps", "-o", "pid=,args=", "-g", str(group)],
                                 stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                                 timeout=30).stdout
    except (OSError, subprocess.TimeoutExpired) as error:
        log("cannot list the hung run's processes: %s" % error)
        return
    log("the hung run's processes:\n" + listing.rstrip())
    if not shutil.which("gdb"):
        log("no gdb: no stacks")
        return
    for line in listing.splitlines():
        pid = line.split()[0]
        try:
            stacks = subprocess.run(
                ["gdb", "-p", pid, "-batch", "-nx", "-ex", "thread apply all bt 30"],
                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60).stdout
        except (OSError, subprocess.TimeoutExpired) as error:
            stacks = "gdb: %s" % error
        frames = [l for l in stacks.splitlines() if l.startswith(("#", "Thread"))]
        log("stacks of %s:\n%s" % (line.strip(), "\n".join(frames[:200])))


def run(command, timeout=120):
    """Runs a command, again where it failed only to reach the X server; its output.

    A run that has not ended after `timeout` seconds is killed with all it started (mpiexec's
    ranks too), and counts as failing to reach the X server only where its output says so: a
    rank that could not connect aborts, and the others can wait for it."""
    for attempt in range(1, ATTEMPTS + 1):
        process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   text=True, start_new_session=True)
        try:
            output, _ = process.communicate(timeout=timeout)
            hung = False
        except subprocess.TimeoutExpired:
            dump_stacks(process.pid)
            os.killpg(process.pid, signal.SIGKILL)
            output, _ = process.communicate()
            hung = True
        x_failure = reached_no_x_server(output)
        if not hung and process.returncode == 0 and not x_failure:
            return output
        if not x_failure or attempt == ATTEMPTS:
            print(output[-6000:])
            if hung:
                what = "did not end in %d s" % timeout
            elif process.returncode != 0:
                what = "failed (exit %d)" % process.returncode
            else:
                what = "rendered without remote rendering"
            raise SystemExit("check.py: %s: %s" % (what, " ".join(command)))
        log("could not reach the X server%s; again (%d of %d)"
            % (" and hung" if hung else "", attempt + 1, ATTEMPTS))
        time.sleep(2)
    raise AssertionError("unreachable")


def pvbatch(options, ranks, name, extra, logged=False):
    """Renders with pvbatch on `ranks` ranks to WORK/NAME.png; the pieces its ranks drew."""
    out = os.path.join(options.work, name + ".png")
    log_file = os.path.join(options.work, name + ".log")
    for stale in [f for f in os.listdir(options.work) if f.startswith(name + ".log")]:
        os.remove(os.path.join(options.work, stale))
    command = MPIEXEC + ["-n", str(ranks), "pvbatch", "--force-offscreen-rendering"]
    if logged:
        command += ["-l", log_file + ",TRACE"]
    command += [RENDER, "--plugin", options.plugin, "--out", out] + extra
    run(command)
    pieces = read_pieces(log_file, ranks) if logged else None
    return pngimage.read_png(out), pieces


PIECE = re.compile(r"SliceCast: rank (\d+) of (\d+) drew extent \[([-\d ]+)\], (\d+) points"
                   r".*, display (\w+)")
# What every rank's mapper must draw with: SliceCast's own OpenGL display (a texture of the
# image's size), which the plugin builds and initialises, not VTK's display helper.
DISPLAY = "vtkOpenGLSliceCastImageDisplay"


def read_pieces(log_file, ranks):
    """{rank: (extent, points)} from the TRACE logs of the ranks (FILE, or FILE.RANK)."""
    files = [log_file] if ranks == 1 else ["%s.%d" % (log_file, r) for r in range(ranks)]
    pieces = {}
    for path in files:
        with open(path, errors="replace") as f:
            for line in f:
                match = PIECE.search(line)
                if match:
                    rank, of = int(match.group(1)), int(match.group(2))
                    if of != ranks:
                        raise SystemExit("check.py: %s: rank %d of %d in a run of %d ranks"
                                         % (path, rank, of, ranks))
                    if match.group(5) != DISPLAY:
                        raise SystemExit("check.py: %s: rank %d drew through %s, not %s"
                                         % (path, rank, match.group(5), DISPLAY))
                    extent = tuple(int(v) for v in match.group(3).split())
                    piece = (extent, int(match.group(4)))
                    if pieces.setdefault(rank, piece) != piece:
                        raise SystemExit("check.py: rank %d drew two pieces: %s and %s"
                                         % (rank, pieces[rank], piece))
    return pieces


def check_pieces(pieces, ranks, whole):
    """Each rank drew one piece, a part of the whole; together they make the whole."""
    failures = []
    if sorted(pieces) != list(range(ranks)):
        failures.append("pieces drawn by ranks %s, not by each of %d" % (sorted(pieces), ranks))
        return failures
    whole_extent, whole_points = whole
    for axis in range(3):
        low = min(p[0][2 * axis] for p in pieces.values())
        high = max(p[0][2 * axis + 1] for p in pieces.values())
        if (low, high) != whole_extent[2 * axis:2 * axis + 2]:
            failures.append("the pieces span %d..%d along axis %d, the whole %d..%d"
                            % (low, high, axis, whole_extent[2 * axis],
                               whole_extent[2 * axis + 1]))
    total = 0
    for rank, (extent, points) in sorted(pieces.items()):
        size = 1
        for axis in range(3):
            size *= extent[2 * axis + 1] - extent[2 * axis] + 1
        if size != points:
            failures.append("rank %d: extent %s has %d points, it reported %d"
                            % (rank, extent, size, points))
        if ranks > 1 and points >= whole_points:
            failures.append("rank %d holds the whole volume (%d points)" % (rank, points))
        total += points
        log("  rank %d of %d drew extent %s, %d points (%.0f%% of the whole)"
            % (rank, ranks, list(extent), points, 100.0 * points / whole_points))
    # Neighbouring pieces share their boundary plane of points, so together they hold a little
    # more than the whole, never less.
    if total < whole_points:
        failures.append("the pieces hold %d points, the whole %d" % (total, whole_points))
    return failures


def scene_arguments(options):
    arguments = ["--scene", options.scene, "--size", str(options.size), "--threads", "1"]
    arguments += ["--data", options.data] if options.data else []
    arguments += ["--shade"] if options.shade else []
    arguments += ["--crop"] if options.crop else []
    return arguments


def command_agree(options):
    arguments = scene_arguments(options)
    name = "%s-%s%s%s" % (os.path.splitext(os.path.basename(options.data or "wavelet"))[0],
                          options.scene, "-shade" if options.shade else "",
                          "-crop" if options.crop else "")
    reference, pieces = pvbatch(options, 1, name + "-1", arguments, logged=True)
    if len(pieces) != 1:
        raise SystemExit("check.py: one rank drew %d pieces" % len(pieces))
    whole = pieces[0]
    log("1 rank: extent %s, %d points" % (list(whole[0]), whole[1]))
    failures = []
    if reference[..., :3].std() < 5:
        failures.append("the one-rank image is flat: nothing was drawn")
    if options.crop:
        uncropped, _ = pvbatch(options, 1, name + "-uncropped",
                               [a for a in arguments if a != "--crop"])
        value = pngimage.psnr(reference, uncropped)
        log("cropped against uncropped, 1 rank: %.1f dB" % value)
        if value > 35:
            failures.append("cropping changed little (%.1f dB against the uncropped)" % value)
    for ranks in options.ranks:
        if ranks == 1:
            continue
        image, pieces = pvbatch(options, ranks, "%s-%d" % (name, ranks), arguments, logged=True)
        value = pngimage.psnr(reference, image)
        log("%d ranks against 1: %.1f dB (floor %.1f)" % (ranks, value, options.floor))
        if value < options.floor:
            failures.append("%d ranks: %.1f dB against one rank, under %.1f"
                            % (ranks, value, options.floor))
        failures += ["%d ranks: %s" % (ranks, f) for f in check_pieces(pieces, ranks, whole)]
    return failures


def command_order(options):
    """For each axis the pieces are split along, seen along it from both sides (parallel
    projection): the pieces that reach the side of the eye cover all the others, which are
    opaque enough to hide what lies behind them. Each pixel's colour names the rank that drew
    it; the ranks seen must be the ones in front, and no pixel may show a hidden rank."""
    failures = []
    for ranks in options.ranks:
        _, pieces = pvbatch(options, ranks, "ranks-%d" % ranks,
                            ["--scene", "ranks", "--size", str(options.size)], logged=True)
        if sorted(pieces) != list(range(ranks)):
            failures.append("%d ranks: pieces drawn by %s" % (ranks, sorted(pieces)))
            continue
        for axis in range(3):
            lows = [p[0][2 * axis] for p in pieces.values()]
            highs = [p[0][2 * axis + 1] for p in pieces.values()]
            if len(set(lows)) == 1:
                continue  # not split along this axis
            for sign, view in ((1, "xyz"[axis]), (-1, "-" + "xyz"[axis])):
                image, _ = pvbatch(options, ranks, "ranks-%d-%s" % (ranks, view.replace("-", "m")),
                                   ["--scene", "ranks", "--size", str(options.size),
                                    "--view-axis=" + view, "--parallel"])
                extreme = max(highs) if sign > 0 else min(lows)
                front = sorted(r for r, p in pieces.items()
                               if p[0][2 * axis + (1 if sign > 0 else 0)] == extreme)
                rgb = image[..., :3].astype(int)
                covered = rgb.max(axis=2) > 100
                owner = rgb.argmax(axis=2)[covered]
                shares = [float((owner == r).mean()) if covered.any() else 0.0
                          for r in range(3)]
                seen = [r for r in range(ranks) if shares[r] > 0.02]
                log("%d ranks, seen from %s: pixels of ranks %s %s, in front %s"
                    % (ranks, view if sign < 0 else "+" + view,
                       list(range(ranks)), [round(shares[r], 3) for r in range(ranks)], front))
                if covered.mean() < 0.1:
                    failures.append("%d ranks, from %s: the volume covers %.0f%% of the image"
                                    % (ranks, view, 100 * covered.mean()))
                elif seen != front:
                    failures.append("%d ranks, from %s: ranks %s seen, ranks %s in front"
                                    % (ranks, view, seen, front))
    return failures


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def pvpython_command():
    """Debian's pvpython, run where it can import ParaView's Python, or None.

    It puts /usr/lib/python3/dist-packages first on its path, where python3-vtk9's vtkmodules
    shadow ParaView's, and crashes on import. In a mount namespace of its own (root, unshare)
    ParaView's vtkmodules are bound over VTK 9.1's for that process alone."""
    python = os.environ.get("PYTHONPATH", "").split(os.pathsep)[0]
    pvpython = os.path.normpath(os.path.join(python, "..", "..", "..", "bin", "pvpython"))
    unshare = shutil.which("unshare")
    if os.geteuid() != 0 or not unshare or not os.path.exists(pvpython):
        return None
    bind = " && ".join("mount --bind %s /usr/lib/python3/dist-packages/%s" % (
        os.path.join(python, name), name) for name in ("vtkmodules", "vtk.py"))
    return [unshare, "--mount", "sh", "-c", bind + ' && exec "$0" "$@"', pvpython]


def serve_and_render(options, arguments, out, client_command):
    """Starts pvserver -n 2, renders with a Python client connected to it; the outputs of both
    and whether the client succeeded."""
    port = free_port()
    server = subprocess.Popen(
        MPIEXEC + ["-n", "2", "pvserver", "--force-offscreen-rendering",
                   "--server-port=%d" % port],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
    lines, client = [], None
    try:
        for line in server.stdout:
            lines.append(line)
            if "Accepting connection" in line:
                try:
                    client = subprocess.run(
                        client_command + [RENDER, "--plugin", options.plugin, "--out", out,
                         "--connect", "localhost:%d" % port] + arguments,
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                        timeout=120)
                except subprocess.TimeoutExpired as hung:
                    # Counted as failing; retried where the server's output names the X server.
                    output = hung.stdout or ""
                    client = subprocess.CompletedProcess(
                        hung.cmd, 1, output if isinstance(output, str) else output.decode())
                break
    finally:
        server.terminate()
        try:
            rest, _ = server.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            # A rank that could not reach the X server aborts, and the other can wait for it
            # in MPI, so that mpiexec does not end: kill them all, and keep what they printed
            # (the line that names the X server is what lets the test try again).
            os.killpg(server.pid, signal.SIGKILL)
            try:
                rest, _ = server.communicate(timeout=30)
            except subprocess.TimeoutExpired:  # a process outside the group holds the pipe
                rest = ""
        lines.append(rest or "")
    return "".join(lines), client.stdout if client else "", bool(client and client.returncode == 0)


def command_server(options):
    """pvserver -n 2 with a client, python3 (paraview.simple on PYTHONPATH) and pvpython where
    it can run (pvpython_command), against pvbatch -n 2."""
    arguments = scene_arguments(options)
    batch, _ = pvbatch(options, 2, "server-pvbatch", arguments)
    clients = [("python3", [sys.executable])]
    pvpython = pvpython_command()
    if pvpython:
        clients.append(("pvpython", pvpython))
    else:
        log("pvpython is not run: it needs root and unshare for a mount namespace of its own")
    failures = []
    for name, command in clients:
        out = os.path.join(options.work, "server-%s.png" % name)
        for attempt in range(1, ATTEMPTS + 1):
            server_output, client_output, succeeded = serve_and_render(
                options, arguments, out, command)
            if succeeded:
                break
            if not reached_no_x_server(server_output + client_output) or attempt == ATTEMPTS:
                print(server_output[-4000:])
                print(client_output[-4000:])
                raise SystemExit("check.py: pvserver or its %s client failed" % name)
            log("pvserver or its client could not reach the X server; again (%d of %d)"
                % (attempt + 1, ATTEMPTS))
            time.sleep(2)
        value = pngimage.psnr(batch, pngimage.read_png(out))
        log("pvserver -n 2 with a %s client against pvbatch -n 2: %.1f dB (floor %.1f)"
            % (name, value, options.floor))
        if value < options.floor:
            failures.append("the %s client's image is %.1f dB from pvbatch's, under %.1f"
                            % (name, value, options.floor))
    return failures


GUI_SCRIPT = """
from paraview.simple import *
LoadPlugin(%(plugin)r, remote=False, ns=globals())
source = Wavelet()
display = Show(source)
ColorBy(display, ("POINTS", "RTData"))
display.SetRepresentationType("SliceCast Volume")
Render()
SaveScreenshot(%(out)r, ImageResolution=[300, 300])
"""


def command_gui(options):
    """The paraview application (Qt) loads the plugin and draws with it."""
    out = os.path.join(options.work, "gui.png")
    script = os.path.join(options.work, "gui.py")
    with open(script, "w") as f:
        f.write(GUI_SCRIPT % {"plugin": options.plugin, "out": out})
    if os.path.exists(out):
        os.remove(out)
    run(["paraview", "--script=" + script, "--exit"])
    image = pngimage.read_png(out)
    spread = float(image[..., :3].std())
    log("the paraview application drew the Wavelet with SliceCast: pixel spread %.1f" % spread)
    return [] if spread > 5 else ["the paraview application's image is flat"]


def command_bench(options):
    arguments = scene_arguments(options) + ["--frames", str(options.frames)]
    rows = []
    for ranks in options.ranks:
        row = [ranks]
        # Each rank its share of the cores (at least one): what ParaView's fixed-point mapper
        # cannot be told, it starts one thread per core in every rank.
        threads = options.threads or max(1, (os.cpu_count() or 1) // ranks)
        for extra in (["--threads", str(threads)],
                      ["--representation", "Volume", "--render-mode", "Ray Cast Only"]):
            command = MPIEXEC + ["-n", str(ranks), "pvbatch", "--force-offscreen-rendering",
                                 RENDER, "--plugin", options.plugin, "--out",
                                 os.path.join(options.work, "bench-%d.png" % ranks)]
            output = run(command + arguments + extra, timeout=900)
            match = re.search(r"median ([\d.]+) ms per frame", output)
            row.append(float(match.group(1)))
        rows.append(row)
        log("%d ranks (SliceCast %d threads each): SliceCast %.1f ms, ParaView's ray cast "
            "%.1f ms per frame" % (ranks, threads, row[1], row[2]))
    print("%s, %s, %dx%d, %d frames each, median; %d cores"
          % (os.path.basename(options.data or "wavelet"), options.scene, options.size,
             options.size, options.frames, os.cpu_count() or 1))
    print("| ranks | SliceCast (ms per frame) | ParaView CPU ray cast (ms per frame) | ratio |")
    print("|---|---|---|---|")
    for ranks, ours, theirs in rows:
        print("| %d | %.1f | %.1f | %.2f |" % (ranks, ours, theirs, theirs / ours))
    return []


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("command", choices=["agree", "order", "server", "gui", "bench"])
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--data")
    parser.add_argument("--scene", default="mri")
    parser.add_argument("--shade", action="store_true")
    parser.add_argument("--crop", action="store_true")
    parser.add_argument("--ranks", type=int, nargs="+")
    parser.add_argument("--size", type=int, default=300)
    parser.add_argument("--floor", type=float, default=50.0)
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--threads", type=int, default=0,
                        help="SliceCast threads per rank in the bench (0: the cores / ranks)")
    options = parser.parse_args()
    if options.ranks is None:
        options.ranks = [2, 3] if options.command == "order" else [1, 2, 3]
    os.makedirs(options.work, exist_ok=True)
    failures = globals()["command_" + options.command](options)
    for failure in failures:
        print("FAIL: " + failure)
    if failures:
        raise SystemExit(1)
    log("passed")


if __name__ == "__main__":
    main()
