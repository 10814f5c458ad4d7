"""projlib."""
