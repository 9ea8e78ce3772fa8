/** Adding, removing and renaming group definitions. */
import * as v from 'valibot';
import type { GraphDocument, GroupDefinition } from './types';
import { GROUP_TYPE, ID_PATTERN } from './types';
import { GroupSchema } from './schema';
import { issuesToDiagnostics } from './schemaIssues';
import { isReservedKey } from './reservedKeys';
import { groupDefinition, groupScope, ROOT, scopeName } from './scopeGraph';
import { applied, failed, type OperationResult } from './operationResult';

/** Where a group definition is used: "node n3 in the root graph", one entry per instance. */
export function groupUsers(doc: GraphDocument, id: string): { scope: string; node: string }[] {
  const users: { scope: string; node: string }[] = [];
  const scan = (nodes: GraphDocument['nodes'], scope: string) => {
    for (const n of nodes) if (n.type === GROUP_TYPE && n.group === id) users.push({ scope, node: n.id });
  };
  scan(doc.nodes, scopeName(ROOT));
  for (const key of Object.keys(doc.groups)) scan(doc.groups[key].nodes, scopeName(groupScope(key)));
  return users;
}

/** Adds a group definition under its id. */
export function addGroup(doc: GraphDocument, group: GroupDefinition): OperationResult {
  const parsed = v.safeParse(GroupSchema, group, { abortEarly: false });
  if (!parsed.success)
    return failed(
      'invalid-group',
      `cannot add group: ${issuesToDiagnostics(parsed.issues)
        .map((d) => d.message)
        .join('; ')}`,
    );
  if (!ID_PATTERN.test(group.id) || isReservedKey(group.id))
    return failed(
      'invalid-id',
      `cannot add group: id "${group.id}" is not valid: use 1 to 64 letters, digits, "_" or "-"`,
    );
  if (groupDefinition(doc, group.id))
    return failed(
      'duplicate-id',
      `cannot add group: a group definition "${group.id}" already exists: pick a fresh id (newId)`,
    );
  return applied({ ...doc, groups: { ...doc.groups, [group.id]: group } }, [{ kind: 'removeGroup', group: group.id }]);
}

/** Removes a group definition that no node uses. */
export function removeGroup(doc: GraphDocument, id: string): OperationResult {
  const def = groupDefinition(doc, id);
  if (!def) return failed('missing-group', `group definition "${id}" does not exist`);
  const users = groupUsers(doc, id).filter((u) => u.scope !== scopeName(groupScope(id)));
  if (users.length > 0) {
    const list = users.map((u) => `node "${u.node}" in ${u.scope}`).join(', ');
    return failed(
      'group-in-use',
      `cannot remove group definition "${id}": it is used by ${list}; delete or ungroup those nodes first`,
    );
  }
  const { [id]: _removed, ...groups } = doc.groups;
  return applied({ ...doc, groups }, [{ kind: 'addGroup', group: def }]);
}

/** Renames a group definition (its id stays). */
export function renameGroup(doc: GraphDocument, id: string, name: string): OperationResult {
  const def = groupDefinition(doc, id);
  if (!def) return failed('missing-group', `group definition "${id}" does not exist`);
  if (typeof name !== 'string')
    return failed('invalid-value', `cannot rename group "${id}": the name must be a string`);
  return applied({ ...doc, groups: { ...doc.groups, [id]: { ...def, name } } }, [
    { kind: 'renameGroup', group: id, name: def.name },
  ]);
}
