"""The application runtime: builds the backend, the policy and the tree from config, and runs them."""
