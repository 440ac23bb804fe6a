// Keeps the rl library non-empty while its sources land.
