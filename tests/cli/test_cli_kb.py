"""The command line for the knowledge base: query, info, check, export, verify, place-at."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
import rdflib

from homekb.cli import main
from homekb.kb.namespaces import KNOWROB, local_name

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
CCRL2 = DATA / "knowrob" / "ccrl2_semantic_map.owl"


def run(capsys, *args):
    status = main(list(args))
    out, err = capsys.readouterr()
    return status, out, err


def test_prolog_query_json_gives_iris_numbers_and_lists(capsys):
    status, out, _ = run(capsys, "query", "--json", "--prolog",
                         "rdf_has(knowrob:'Drawer13', knowrob:openingTrajectory, T), "
                         "findall(P, rdf_has(T, knowrob:pointOnTrajectory, P), Ps)")
    assert status == 0
    [answer] = json.loads(out)
    assert answer["T"] == str(KNOWROB.ArmTrajectory1)
    assert isinstance(answer["Ps"], list) and len(answer["Ps"]) >= 5
    status, out, _ = run(capsys, "query", "--json", "--prolog",
                         "object_dimensions(knowrob:'Drawer13', D, W, H)")
    assert json.loads(out) == [{"D": 0.572, "W": 0.289, "H": 1.318}]


def test_prolog_query_text_output(capsys):
    status, out, _ = run(capsys, "query", "--prolog",
                         "rdf_has(knowrob:'Drawer13', knowrob:openingTrajectory, T)")
    assert status == 0 and out.strip() == "T = knowrob:ArmTrajectory1."
    status, out, _ = run(capsys, "query", "--prolog", "rdf_has(knowrob:'Drawer13', knowrob:x, T)")
    assert status == 1 and out.strip() == "false."


def test_sparql_json_is_the_sparql_results_format(capsys):
    status, out, _ = run(capsys, "query", "--json", "--sparql",
                         "SELECT ?part WHERE "
                         "{ knowrob:Drawer13 knowrob:properPhysicalParts ?part }")
    table = json.loads(out)
    assert status == 0 and table["head"]["vars"] == ["part"]
    parts = {b["part"]["value"] for b in table["results"]["bindings"]}
    assert str(KNOWROB.Door16) in parts


@pytest.mark.skipif(not CCRL2.exists(), reason=f"shared data not found at {CCRL2}")
def test_info_and_sparql_on_the_ccrl2_map(capsys):
    status, out, _ = run(capsys, "info", "--json", "--map", str(CCRL2))
    info = json.loads(out)
    [entry] = info["maps"]
    assert entry["map"] == "http://knowrob.org/kb/ias_semantic_map.owl#SemanticEnvironmentMap0"
    assert len(entry["root_objects"]) == 23
    assert str(KNOWROB.CounterTop205) in entry["root_objects"]
    status, out, _ = run(capsys, "query", "--json", "--map", str(CCRL2), "--sparql",
                         "SELECT ?d ?w ?h ?l WHERE { knowrob:CounterTop205 "
                         "knowrob:depthOfObject ?d ; knowrob:widthOfObject ?w ; "
                         "knowrob:heightOfObject ?h ; rdfs:label ?l }")
    [row] = json.loads(out)["results"]["bindings"]
    assert float(row["d"]["value"]) == pytest.approx(2.05, abs=1e-4)
    assert float(row["w"]["value"]) == pytest.approx(0.575, abs=1e-4)
    assert float(row["h"]["value"]) == pytest.approx(0.02, abs=1e-4)
    assert row["l"]["value"] == "Counter"


def test_export_writes_parseable_turtle_and_xml(capsys, tmp_path):
    for fmt, parser in (("turtle", "turtle"), ("xml", "xml")):
        target = tmp_path / f"demo.{fmt}"
        status, out, _ = run(capsys, "export", "--format", fmt, "-o", str(target))
        assert status == 0 and "wrote" in out
        graph = rdflib.Graph().parse(target, format=parser)
        assert (KNOWROB.Drawer13, KNOWROB.properPhysicalParts, KNOWROB.Door16) in graph


def test_check_reports_the_demo_home_consistent(capsys):
    status, out, _ = run(capsys, "check", "--json")
    report = json.loads(out)
    assert status == 0 and report["consistent"] is True
    assert report["inconsistent_individuals"] == []


def test_verify_and_place_at_json(capsys):
    status, out, _ = run(capsys, "verify", "--json", "Cup67", "Cup81")
    verdicts = {v["object"]: v for v in json.loads(out)}
    assert status == 1  # Cup81 is misplaced
    assert verdicts[str(KNOWROB.Cup67)]["verdict"] == "correct"
    assert verdicts[str(KNOWROB.Cup81)]["verdict"] == "misplaced"
    status, out, _ = run(capsys, "place-at", "--json", "Cup81", "1.35", "3.70", "0.45")
    task = json.loads(out)
    assert task["target"] == str(KNOWROB.Dishwasher30)
    assert [s["action"] for s in task["steps"]] == ["open", "place-in", "close"]


def test_verify_takes_a_kind_of_object(capsys):
    # "cup": every cup of the map, each once
    status, out, _ = run(capsys, "verify", "--json", "cup", "Cup81")
    verified = [v["object"] for v in json.loads(out)]
    assert status == 1 and len(verified) == 7 and len(set(verified)) == 7
    assert all(local_name(v).startswith("Cup") for v in verified)


@pytest.mark.parametrize("args, fragment", [
    (["query", "--prolog", "rdf_has(X, Y"], "query:1:"),
    (["query", "--prolog", "rdf_has(zz:'a', P, O)"], "unknown prefix zz"),
    (["query", "--prolog", "no_such_predicate(X)"], "unknown procedure no_such_predicate/1"),
    (["query", "--sparql", "SELECT ?x WHERE { ?x "], "SPARQL error"),
    (["info", "--map", "/nonexistent/map.owl"], "/nonexistent/map.owl"),
    (["verify", "Cup68"], "Cup67"),
    # words that name furniture, or a kind the map has none of, say so
    (["verify", "the sofa"], "'the sofa' names knowrob:Sofa110, which is no movable object"),
    (["verify", "mug"], "the map has no 'mug' (knowrob:DrinkingMug)"),
    (["place-at", "Cup67", "100", "100", "1"], "outside the map"),
])
def test_bad_input_is_one_line_with_exit_2(capsys, args, fragment):
    status, _, err = run(capsys, *args)
    assert status == 2
    lines = [line for line in err.splitlines() if not line.startswith("warning:")]
    assert len(lines) == 1 and fragment in lines[0], err


@pytest.mark.parametrize("args, fragment", [
    (["verify", "--json", "Cup68"], "Cup67"),
    (["query", "--json", "--sparql", "SELECT ?x WHERE { ?x "], "SPARQL error"),
    (["belongs", "cup", "--candidates", "kitchen|flurble", "--json"], "'flurble'"),
])
def test_bad_input_with_json_prints_the_error_as_json_too(capsys, args, fragment):
    status, out, err = run(capsys, *args)
    assert status == 2
    error = json.loads(out)["error"]
    assert fragment in error and error in err


def test_malformed_map_names_file_and_line_without_traceback(tmp_path):
    broken = tmp_path / "broken.owl"
    broken.write_text('<?xml version="1.0"?>\n<rdf:RDF xmlns:rdf='
                      '"http://www.w3.org/1999/02/22-rdf-syntax-ns#">\n<oops>\n</rdf:RDF>\n')
    result = subprocess.run([sys.executable, "-m", "homekb.cli", "info", "--map", str(broken)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert f"{broken}:" in result.stderr and "error" in result.stderr
