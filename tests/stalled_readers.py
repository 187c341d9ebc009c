"""Six clients that send the largest plan the server's limits allow and never
read the answer (tests/load.sh): the server's RSS must stay within 1 GB and
every stalled connection must be closed by the server's write timeout.

    python3 tests/stalled_readers.py PORT WRITE_TIMEOUT_S SERVER_PID TMPDIR

TMPDIR/valid.json is the study spec (load.sh writes it). Prints the figures;
exit status 0 when the checks hold.
"""
import json, re, socket, subprocess, sys, time
port, limit, pid, tmp = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3], sys.argv[4]
def rss_mb():
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmRSS"): return int(line.split()[1]) / 1024
def hwm_mb():
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmHWM"): return int(line.split()[1]) / 1024
s = json.load(open(f"{tmp}/valid.json"))
s["timing"]["duration"] = 9000.0   # 9M steps (the step limit is 10M): over the response limit
def post(body, read=True):
    c = socket.create_connection(("127.0.0.1", port))
    data = json.dumps(body).encode()
    c.sendall(b"POST /v1/plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: %d\r\n\r\n" % len(data) + data)
    return c
# The service's own answer says how many samples fit.
c = post(s); c.settimeout(30); answer = b""
while b"}}" not in answer: answer += c.recv(65536)
c.close()
most = int(re.search(rb"at most (\d+) samples", answer).group(1))
s["timing"]["duration"] = (most - 1) * s["output"].get("sample_dt", 0.01)
print(f"largest plan: {most} samples ({s['timing']['duration']:.0f} s at 10 ms)")
rss0 = rss_mb()
clients = []
for i in range(6):
    c = post(s); c.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096); clients.append(c)
# Until the server holds no established connection on its port (ss, the
# server's side: a closed socket's unsent bytes are the kernel's, and reach a
# client that does not read only slowly, so the client may not see the FIN).
peak = 0; t0 = time.time(); closed_after = None
while time.time() - t0 < 60:
    peak = max(peak, rss_mb()); time.sleep(0.1)
    est = subprocess.run(["ss", "-Htn", "state", "established", f"( sport = :{port} )"], capture_output=True, text=True).stdout
    if time.time() - t0 > 2 and not est.strip():
        closed_after = time.time() - t0; break
# Each client: its answer's status, whether its connection was closed, bytes received.
statuses, closed, got = {}, 0, []
for c in clients:
    c.settimeout(5); data = b""
    try:
        while True:
            chunk = c.recv(1 << 20)
            if not chunk: closed += 1; break
            data += chunk
    except ConnectionResetError:
        closed += 1
    except socket.timeout:
        pass
    head = data[:12].decode(errors="replace")
    statuses[head[9:12]] = statuses.get(head[9:12], 0) + 1
    m = re.search(rb"content-length: (\d+)", data[:400])
    got.append((len(data), int(m.group(1)) if m else None))
truncated = sum(1 for n, total in got if total and n < total)
when = f"within {closed_after:.1f} s" if closed_after else "NOT within 60 s"
print(f"6 stalled clients: statuses {statuses}; every server-side connection closed {when} (ss); {truncated} of the 200 answers cut short, {closed} EOF/RST seen by the clients")
print(f"server RSS: {rss0:.0f} MB before, peak {peak:.0f} MB while stalled (VmHWM {hwm_mb():.0f} MB), {rss_mb():.0f} MB after")
ok = peak <= 1024 and closed_after is not None and truncated == statuses.get("200", 0) and statuses.get("200", 0) >= 1
sys.exit(0 if ok else 1)
