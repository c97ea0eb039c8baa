import json

import numpy as np
import pytest

import graspkit as gk
from conftest import EXAMPLES


@pytest.fixture
def stored(cli, box, work):
    """box.stl planned with the Panda hand, in grasps.db through Python."""
    m = gk.Mesh.load(box)
    r = gk.plan(m, "panda-hand", grasps=20, seed=0)
    db = gk.GraspDb(work / "grasps.db")
    imported = db.import_grasps(r.grasps, object=m)
    assert imported.imported == 20
    return db, r


def test_import_list_and_export(stored, cli):
    db, r = stored
    listing = db.objects()
    assert listing[0].name == "box"
    assert cli.json("db", "list", "--db", "grasps.db", "--json") == [o.to_dict() for o in listing]
    back = db.export("box")
    assert len(back) == 20
    np.testing.assert_array_equal(back.epsilon, r.grasps.epsilon)


def test_review_is_seen_by_the_cli(stored, cli):
    db, _ = stored
    ids = [int(i) for i in db.export("box").ids[:3]]
    assert db.review(ids, "rejected", reason="too close to the edge") == 3
    assert len(db.export("box")) == 17
    counts = cli.json("db", "list", "--db", "grasps.db", "--json")[0]
    assert "17" in json.dumps(counts) or 17 in json.dumps(counts)
    with pytest.raises(gk.InputError, match="review: expected"):
        db.review(ids, "maybe")


def test_select_matches_the_cli(stored, cli):
    db, _ = stored
    config = str(EXAMPLES / "select.yaml")
    seen = str(EXAMPLES / "box_seen_pose.json")
    expected = cli.json("select", "--db", "grasps.db", "--object", "box", "--object-pose", seen,
                        "--config", config, "--json")
    p = json.load(open(seen))
    X_BO = ([p["position"][k] for k in "xyz"], [p["orientation"][k] for k in "xyzw"])
    got = db.selector(config).select("box", X_BO).to_dict()
    got.pop("micros"), expected.pop("micros")
    assert got == expected
    assert got["best"] is not None


def test_check_and_a_corrupt_database(stored, work):
    db, _ = stored
    c = db.check()
    assert c.grasps == 20
    (work / "bad.db").write_bytes(b"SQLite format 3\x00" + b"\xff" * 4000)
    with pytest.raises(gk.CorruptDataError):
        gk.GraspDb(work / "bad.db").objects()
    with pytest.raises(gk.NotFoundError):
        db.export("no-such-object")
