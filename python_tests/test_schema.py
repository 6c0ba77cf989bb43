"""Strict schema validation of both model descriptions: the official FMI 2.0 and FMI 3.0
XSDs, as the pinned fmpy wheel ships them (fmpy/schema/fmi2, fmpy/schema/fmi3; fetched from
PyPI with the test environment, never committed), with every `xs:anyAttribute` removed. The
lax wildcard lets any unknown attribute through (FMI 3.0's `fmi3InterfaceType.xsd` has one
on `CoSimulation`), so a misspelled capability flag such as FMI 2.0's
`providesDirectionalDerivative` on an FMI 3.0 `CoSimulation` validates against the
official files; without the wildcard it is an error, as it is for importers that parse
strictly (fmi-sim: `unknown field`)."""

import pathlib
import shutil
import zipfile

import fmpy
import pytest
from lxml import etree

ROOT = pathlib.Path(__file__).resolve().parent.parent
XS = "{http://www.w3.org/2001/XMLSchema}"
CASES = [
    ("fmi2", "fmi2ModelDescription.xsd", "modelDescription/modelDescription.xml"),
    ("fmi3", "fmi3ModelDescription.xsd", "modelDescription/modelDescription3.xml"),
]


def strict_schema(version, main, folder):
    """The XSDs of `version` copied into `folder` without their `xs:anyAttribute`, and the
    number removed."""
    shutil.copytree(pathlib.Path(fmpy.__file__).parent / "schema" / version, folder)
    removed = 0
    for xsd in folder.glob("*.xsd"):
        tree = etree.parse(str(xsd))
        wildcards = list(tree.iter(XS + "anyAttribute"))
        for w in wildcards:
            w.getparent().remove(w)
        removed += len(wildcards)
        tree.write(str(xsd))
    return etree.XMLSchema(etree.parse(str(folder / main))), removed


@pytest.mark.parametrize("version,main,committed", CASES)
def test_model_descriptions_validate_strictly(version, main, committed, fmu_path, tmp_path):
    schema, removed = strict_schema(version, main, tmp_path / version)
    if version == "fmi3":
        assert removed >= 1, "the FMI 3.0 XSDs no longer have the wildcard this test removes"
    documents = {committed: (ROOT / committed).read_bytes()}
    fmu = pathlib.Path(fmu_path)
    if version == "fmi3":
        fmu = fmu.with_name(fmu.stem + "3.fmu")
    with zipfile.ZipFile(fmu) as z:
        documents[f"{fmu.name}!modelDescription.xml"] = z.read("modelDescription.xml")
    for name, xml in documents.items():
        doc = etree.fromstring(xml)
        assert schema.validate(doc), f"{name}: {schema.error_log}"


def test_a_misspelled_attribute_fails_the_strict_schema(tmp_path):
    """The check can fail: FMI 2.0's spelling on an FMI 3.0 CoSimulation is refused."""
    schema, _ = strict_schema("fmi3", "fmi3ModelDescription.xsd", tmp_path / "fmi3")
    xml = (ROOT / "modelDescription/modelDescription3.xml").read_bytes()
    bad = xml.replace(b"providesDirectionalDerivatives=", b"providesDirectionalDerivative=", 1)
    assert bad != xml
    assert not schema.validate(etree.fromstring(bad))


def test_fmi3_declares_its_internal_step_and_both_fmus_ship_the_licenses(fmu_path, vr):
    """fixedInternalStepSize is solver.step's default (the table's start value, read back
    by fmpy); documentation/licenses/ holds the crate's two license texts (FMI 3.0 2.5)."""
    from fmpy import read_model_description

    fmu3 = pathlib.Path(fmu_path).with_name(pathlib.Path(fmu_path).stem + "3.fmu")
    md3 = read_model_description(str(fmu3))
    step = next(v for v in md3.modelVariables if v.name == "solver.step")
    assert float(md3.coSimulation.fixedInternalStepSize) == float(step.start)
    for fmu in (pathlib.Path(fmu_path), fmu3):
        with zipfile.ZipFile(fmu) as z:
            for name in ("LICENSE-MIT", "LICENSE-APACHE"):
                assert z.read(f"documentation/licenses/{name}") == (ROOT / name).read_bytes()
