import os
import sys

# the tests import the package from the checkout whether or not it is installed
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# chapters run by papermill outside the checkout (tmp_path) find its notebooks through
# $GEARMODEL_ROOT (gearmodel.paper.chapters.repository)
os.environ.setdefault("GEARMODEL_ROOT", os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
