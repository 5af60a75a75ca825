"""The workflow's configuration: validation with messages for people (key, value, allowed)."""
