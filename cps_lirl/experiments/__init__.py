"""Running, evaluating, sweeping and reporting experiments."""
