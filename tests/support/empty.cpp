// Anchor for the generated test shader table.
