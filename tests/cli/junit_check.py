"""Reads a JUnit XML file with junitparser (Debian's python3-junitparser), as a CI server would,
and prints what it found as JSON: per suite its name, tests, failures and cases (name, time,
the failure's type and message)."""
import json
import sys

from junitparser import Failure, JUnitXml

xml = JUnitXml.fromfile(sys.argv[1])
suites = []
for suite in xml:
    cases = []
    for case in suite:
        failures = [r for r in case.result if isinstance(r, Failure)]
        cases.append({"name": case.name, "classname": case.classname, "time": case.time,
                      "failure": [failures[0].type, failures[0].message, failures[0].text] if failures else None})
    suites.append({"name": suite.name, "tests": suite.tests, "failures": suite.failures, "cases": cases})
print(json.dumps({"tests": xml.tests, "failures": xml.failures, "suites": suites}))
