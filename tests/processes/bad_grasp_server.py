#!/usr/bin/env python3
"""Grasp processes that misbehave, one per argument (tests/cli/plugin_cli_test.cc): they read a
request and then answer garbage, die, hang, answer a field of the wrong type, answer an error,
or answer the wrong request's id."""
import json
import sys
import time

mode = sys.argv[1]
for line in sys.stdin:
    request = json.loads(line)
    if mode == "garbage":
        print("this is not json", flush=True)
    elif mode == "die":
        sys.exit(3)
    elif mode == "hang":
        time.sleep(3600)
    elif mode == "wrong_type":
        print(json.dumps({"id": request["id"], "candidates": [
            {"position": [0.5, 0, 0.1], "quaternion_wxyz": [1, 0, 0, 0], "width": 0.06, "score": "high"}]}), flush=True)
    elif mode == "error":
        print(json.dumps({"id": request["id"], "error": "the model is still loading"}), flush=True)
    elif mode == "wrong_id":
        print(json.dumps({"id": request["id"] + 1, "candidates": []}), flush=True)
