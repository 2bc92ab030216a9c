"""The planner service: instructions, ERCP clarification dialogues, plans, selection."""
