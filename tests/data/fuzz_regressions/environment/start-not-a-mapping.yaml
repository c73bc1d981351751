plan: plan.json
start: 5
