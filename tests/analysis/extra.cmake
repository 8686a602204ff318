# The scipy comparison skips (exit 77) where /usr/bin/python3 lacks scipy.
set_tests_properties(analysis/test_welch_scipy PROPERTIES SKIP_RETURN_CODE 77)
