// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSMDIGSourceProxy
 * @brief Source proxy whose read-only results are those of the current execution, or unknown.
 *
 * The results are the information-only properties whose hints hold `<ExecutionResult/>`
 * (DIGExtract's Genus, PaperHandles, NumberOfLevels, NumberOfDIGs); their XML default value (-1)
 * means "unknown". XML tag: `<DIGSourceProxy>` instead of `<SourceProxy>`.
 *
 * ParaView 5.11 pulls information-only properties only in UpdatePipelineInformation, which the
 * Properties panel calls right after Apply has pushed the new settings and before the view
 * updates the pipeline: the panel showed the previous execution's numbers; after a chain built
 * from Python or loaded from a state file nothing pulled them at all (-1). This proxy
 * - pulls the results after each execution of its pipeline (PostUpdateData, however it was
 *   updated: the view after Apply, UpdatePipeline or Fetch from Python, a loaded state's render);
 * - sets them to unknown as soon as it or anything upstream is modified (MarkDirty), and keeps
 *   them unknown until the next execution, whoever pulls information in between.
 * It fires ResultsChangedEvent after either, for widgets that show why a value is unknown.
 */
#ifndef vtkSMDIGSourceProxy_h
#define vtkSMDIGSourceProxy_h

#include "DIGServerManagerModule.h"

#include <vtkCommand.h>
#include <vtkSMSourceProxy.h>

class DIGSERVERMANAGER_EXPORT vtkSMDIGSourceProxy : public vtkSMSourceProxy
{
public:
  static vtkSMDIGSourceProxy* New();
  vtkTypeMacro(vtkSMDIGSourceProxy, vtkSMSourceProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum
  {
    ResultsChangedEvent = vtkCommand::UserEvent + 1401
  };

  /// True when the pipeline has run since the last change of the proxy or its inputs: the
  /// results then hold that execution's values (-1 still where the filter could not tell).
  bool HasCurrentResults() const { return !this->NeedsUpdate; }

  /// Whether a property is one of the results (information-only, hinted ExecutionResult).
  static bool IsExecutionResult(vtkSMProperty* property);

  void MarkDirty(vtkSMProxy* modifiedProxy) override;
  void PostUpdateData(bool usingCache) override;

protected:
  vtkSMDIGSourceProxy() = default;
  ~vtkSMDIGSourceProxy() override = default;

  void UpdatePropertyInformationInternal(vtkSMProperty* property = nullptr) override;

private:
  vtkSMDIGSourceProxy(const vtkSMDIGSourceProxy&) = delete;
  void operator=(const vtkSMDIGSourceProxy&) = delete;

  /// The results back to their XML default, "unknown".
  void ForgetResults();
};

#endif
