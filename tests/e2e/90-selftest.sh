# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# --self-test.
# ---- self-test ----
run --self-test
check "--self-test" 0 " 0 failed"
grep -q '^FAIL' "$T/out" && bad "self-test has a failing line" || ok
