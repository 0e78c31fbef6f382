import os
import sys

# the tests import the package from the checkout whether or not it is installed
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
