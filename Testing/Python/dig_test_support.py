"""Shared set-up of the pvpython tests: load the plugin named on the command line."""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin

PLUGIN = sys.argv[1]
DATA = sys.argv[2]


def load():
    """Loads the DIG plugin into paraview.simple (as the GUI's Plugin Manager would)."""
    LoadPlugin(PLUGIN, remote=False, ns=sys.modules["__main__"].__dict__)


def data(name):
    return os.path.join(DATA, name)


def fetch(proxy):
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy)


def field(dataset, name):
    array = dataset.GetFieldData().GetArray(name)
    assert array is not None, "missing field array %s" % name
    return array.GetValue(0)


def check(condition, message):
    if not condition:
        print("FAIL:", message)
        sys.exit(1)
    print("ok:", message)
