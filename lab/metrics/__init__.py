"""Episode metrics: task, tracking and feasibility."""
