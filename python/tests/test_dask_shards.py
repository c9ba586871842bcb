"""Shards from Python, on a Dask cluster (docs/cluster.md): `fc_triples(..., shard=(k, N))` and
`fc_pairs(..., shard=(k, N))` run as Dask tasks on a LocalCluster of worker processes, gathered
into one array equal to the single-process one, and each shard equal to `enumerate --shard k/N`.
"""
import os
import subprocess

import numpy as np
import pytest

import exactgrasp as eg

import distributed  # python3-distributed (scripts/setup.sh installs it): never skipped
BINARY = os.environ.get("EXACTGRASP_BINARY")


def square(n=48):
    """n contacts on a square's boundary: axis-aligned normals, mu 1/2 and 1 (degenerate)."""
    pos, nor, mu = [], [], []
    for k in range(n):
        s, t = k % 4, k // 4
        pos.append([(t, 0), (12, t), (t, 12), (0, t)][s])
        nor.append([(0, 1), (-1, 0), (0, -1), (1, 0)][s])
        mu.append("1" if k % 3 == 0 else "1/2")
    return eg.contacts(pos, nor, mu)


def shard_triples(text, k, n):
    # Runs in a worker process: the contacts travel as their exact text (Contacts.text()).
    import exactgrasp
    return exactgrasp.fc_triples(exactgrasp.parse(text, "shard.txt"), shard=(k, n))


def shard_pairs(text, k, n):
    import exactgrasp
    return exactgrasp.fc_pairs(exactgrasp.parse(text, "shard.txt"), shard=(k, n))


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as c:
            yield c


def test_dask_shards_gather_to_the_single_process_array(client):
    c = square()
    whole = eg.fc_triples(c)
    assert len(whole) > 1000
    text = c.text()
    for n in (1, 3, 7):
        futures = [client.submit(shard_triples, text, k, n, pure=False) for k in range(n)]
        parts = client.gather(futures)
        assert all(p.dtype == np.int32 and p.shape[1:] == (3,) for p in parts)
        assert np.array_equal(np.concatenate(parts), whole)
        # Each shard's triples have their smallest index in one consecutive range of anchors.
        firsts = [set(p[:, 0].tolist()) for p in parts if len(p)]
        for a, b in zip(firsts, firsts[1:]):
            assert max(a) < min(b)
    pairs = client.gather([client.submit(shard_pairs, text, k, 4, pure=False) for k in range(4)])
    assert np.array_equal(np.concatenate(pairs), eg.fc_pairs(c))


def test_a_shard_is_the_command_lines_shard(tmp_path):
    if not BINARY:
        pytest.skip("EXACTGRASP_BINARY not set (ctest sets it)")
    c = square(40)
    path = tmp_path / "c.txt"
    path.write_text(c.text())
    for k in range(3):
        out = subprocess.run([BINARY, "enumerate", "--shard", f"{k}/3", str(path)], check=True,
                             capture_output=True, text=True).stdout
        mine = "".join(f"{i} {j} {l}\n" for i, j, l in eg.fc_triples(c, shard=(k, 3)).tolist())
        assert mine == out
        for engine in ("brute", "fast", "double-brute"):
            assert np.array_equal(eg.fc_triples(c, engine, shard=(k, 3)), eg.fc_triples(c, shard=(k, 3)))


def test_bad_shards_are_errors():
    c = square(8)
    for bad in [(3, 3), (-1, 2), (0, 0), (0, 2 ** 20 + 1)]:
        with pytest.raises(eg.InputError, match="shard: expected"):
            eg.fc_triples(c, shard=bad)
    for bad in ["0/2", (0.0, 2), (True, 2), (0, 1, 2), 3]:
        with pytest.raises(TypeError, match="shard"):
            eg.fc_triples(c, shard=bad)
    with pytest.raises(eg.InputError, match="shard: expected"):
        eg.fc_pairs(c, shard=(2, 2))
