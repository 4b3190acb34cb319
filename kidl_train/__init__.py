"""kidl-train: scenarios, LLM teacher, voting, stability-constrained distillation, evaluation."""
