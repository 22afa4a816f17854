# simulator tests (lib/sim)
